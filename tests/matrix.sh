#!/usr/bin/env bash
# The test matrix (the README's test command; CI runs it): every suite as this device runs it by
# default, then the kernel, stereo, graph and diffusion suites on the code paths that other
# devices take (after a lint stage: shaders/generated is what shaders/gen makes, cargo fmt --check,
# clippy with warnings as errors):
#   portable   GEOSTEREO_NO_SUBGROUPS=1 GEOSTEREO_TILED=1: the kernels GPUs run (no subgroup-tiled
#              variants; the workgroup-memory tiled matmul, conv2d and attention)
#   sg4        lavapipe at 128 bits: 4-lane subgroups, where the tiled kernels are refused
#   sg16       lavapipe at 512 bits (Mesa >= 25, hosts with AVX-512): 16-lane subgroups
# Mesa 25 comes from Debian bookworm-backports, unpacked into target/mesa25 (it does not replace
# the system's driver); without AVX-512 or that suite sg16 is reported as skipped.
# With Open MPI (mpirun, mpicc) and libclang installed, every row builds with the `mpi` feature,
# so the default row also runs the data-parallel suite (tests/dist.rs: 2 ranks on lavapipe).
# Then the Python package: built by pip from the repository (maturin, release) into a venv in
# target/pyenv, its pytest suite run against the CLI that `cargo test` built.
# Prints a table of configuration x suite x result and the time each took.
set -uo pipefail
cd "$(dirname "$0")/.."
export NODEVICE_SELECT=1
SUITES=(kernels stereo graph diffusion)
declare -a ROWS
fail=0

run() { # name, env assignments..., -- cargo args...
  local name=$1; shift
  local envs=()
  while [ "$1" != "--" ]; do envs+=("$1"); shift; done
  shift
  local t0=$SECONDS
  if env "${envs[@]}" cargo test --locked "${features[@]}" "$@"; then r=pass; else r=FAIL; fail=1; fi
  ROWS+=("$(printf '%-10s %-40s %-5s %5d s' "$name" "${*:-all suites}" "$r" $((SECONDS - t0)))")
}

suite_args=()
for s in "${SUITES[@]}"; do suite_args+=(--test "$s"); done
features=()
if command -v mpirun >/dev/null && command -v mpicc >/dev/null && ls /usr/lib/llvm-*/lib/libclang.so >/dev/null 2>&1; then
  features=(--features mpi)
fi

lint() { # formatting and clippy, warnings as errors
  local t0=$SECONDS
  if shaders/gen/regenerate.sh --check && cargo fmt --all --check && cargo clippy --locked --all-targets --workspace -- -D warnings \
    && { [ ${#features[@]} -eq 0 ] || cargo clippy --locked "${features[@]}" --lib --bins --test dist -- -D warnings; }; then r=pass; else r=FAIL; fail=1; fi
  ROWS+=("$(printf '%-10s %-40s %-5s %5d s' lint "generated shaders, fmt, clippy -D warnings" "$r" $((SECONDS - t0)))")
}

lint
run default -- 
[ ${#features[@]} -gt 0 ] || ROWS+=("$(printf '%-10s %-40s %-5s' mpi "--features mpi --test dist" skipped) (needs openmpi-bin libopenmpi-dev libclang-dev)")
run portable GEOSTEREO_NO_SUBGROUPS=1 GEOSTEREO_TILED=1 -- "${suite_args[@]}"
run sg4 LP_NATIVE_VECTOR_WIDTH=128 -- "${suite_args[@]}"

mesa25() { # unpacks Mesa 25's lavapipe (and the libdrm it needs) from bookworm-backports
  local dir=target/mesa25
  [ -f "$dir/lvp_icd.json" ] && return 0
  command -v apt-get >/dev/null || return 1
  grep -rqs bookworm-backports /etc/apt/sources.list /etc/apt/sources.list.d/ || {
    printf 'Types: deb\nURIs: http://deb.debian.org/debian\nSuites: bookworm-backports\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
      > /etc/apt/sources.list.d/geostereo-backports.sources 2>/dev/null || return 1
    apt-get update -qq >/dev/null 2>&1 || return 1
  }
  mkdir -p "$dir" && (cd "$dir" && apt-get download -qq -t bookworm-backports mesa-vulkan-drivers libdrm2 libdrm-amdgpu1 >/dev/null 2>&1) || return 1
  for d in "$dir"/*.deb; do dpkg -x "$d" "$dir/root" || return 1; done
  local lib=$PWD/$dir/root/usr/lib/x86_64-linux-gnu
  sed "s|\"libvulkan_lvp.so\"|\"$lib/libvulkan_lvp.so\"|" "$dir/root/usr/share/vulkan/icd.d/lvp_icd.json" > "$dir/lvp_icd.json"
}

if grep -q avx512f /proc/cpuinfo && mesa25; then
  lib=$PWD/target/mesa25/root/usr/lib/x86_64-linux-gnu
  run sg16 VK_ICD_FILENAMES="$PWD/target/mesa25/lvp_icd.json" LD_LIBRARY_PATH="$lib" LP_NATIVE_VECTOR_WIDTH=512 -- "${suite_args[@]}"
else
  ROWS+=("$(printf '%-10s %-40s %-5s' sg16 "${suite_args[*]}" skipped) (needs AVX-512 and Debian bookworm-backports)")
fi

python_package() { # pip install . into target/pyenv, then pytest
  local venv=target/pyenv
  [ -x "$venv/bin/python" ] || python3 -m venv "$venv" || return 1
  "$venv/bin/pip" install -q --upgrade maturin pytest pillow numpy || return 1
  "$venv/bin/pip" install -q . || return 1
  GEOSTEREO_CLI="${GEOSTEREO_CLI:-$PWD/target/debug/geostereo}" "$venv/bin/python" -m pytest -q python/tests
}
t0=$SECONDS
if python_package; then r=pass; else r=FAIL; fail=1; fi
ROWS+=("$(printf '%-10s %-40s %-5s %5d s' python "pip install . && pytest python/tests" "$r" $((SECONDS - t0)))")

echo
echo "configuration  suites                                   result  time"
printf '%s\n' "${ROWS[@]}"
exit $fail
