#!/usr/bin/env bash
# Data-parallel step time on this machine: each config (benches/dist/*.json, batch 2) trained by
# one process and by `mpirun -n 2` (one lavapipe thread per rank); prints the step-time lines of
# train.log (step time, all-reduce share, bytes sent per rank per step) and whether both runs
# ended with the same weights. Needs a build with `--features mpi` and Open MPI.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --locked --features mpi
export NODEVICE_SELECT=1 GEOSTEREO_PROGRESS=off OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
out=$(mktemp -d)
for cfg in benches/dist/*.json; do
  name=$(basename "$cfg" .json)
  target/release/geostereo train --config "$cfg" --out "$out/$name-1" >/dev/null 2>&1
  LP_NUM_THREADS=1 mpirun -n 2 --bind-to none -x LP_NUM_THREADS -x GEOSTEREO_PROGRESS \
    target/release/geostereo train --config "$cfg" --out "$out/$name-2" >/dev/null 2>&1
  echo "$name, 1 process: $(grep 'step time' "$out/$name-1/train.log")"
  echo "$name, 2 ranks:   $(grep 'step time' "$out/$name-2/train.log")"
  cmp -s "$out/$name-1/stereo.safetensors" "$out/$name-2/stereo.safetensors" && echo "$name: the same stereo weights" || echo "$name: the stereo weights DIFFER"
done
rm -rf "$out"
