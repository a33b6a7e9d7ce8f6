#!/usr/bin/env bash
# Regenerates shaders/generated/ with each generator's pinned arguments (the ones the committed
# files were made with). `--check` writes them into a scratch folder instead and fails on any
# difference from the committed files (CI); the working tree is not touched.
set -euo pipefail
cd "$(dirname "$0")/../.."
gen() {
  python3 shaders/gen/attention_lanes.py
  python3 shaders/gen/attention_sg.py 4 2   # 32 query rows per workgroup, 16 in the gradient kernels
  python3 shaders/gen/conv2d_sg.py
  python3 shaders/gen/matmul_sg.py 4 2      # a 32 x 64 tile of C per workgroup
  python3 shaders/gen/matmul_backward_a.py 8  # 8 x 8 blocks of dA per invocation
}
if [ "${1:-}" = "--check" ]; then
  scratch=$(mktemp -d)
  trap 'rm -rf "$scratch"' EXIT
  GEOSTEREO_GENERATED=$scratch gen >/dev/null
  if ! diff -r "$scratch" shaders/generated >/dev/null; then
    diff -r "$scratch" shaders/generated | head -20
    echo "shaders/generated is not what shaders/gen makes: run shaders/gen/regenerate.sh and commit" >&2
    exit 1
  fi
else
  gen
fi
