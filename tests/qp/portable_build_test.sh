#!/usr/bin/env bash
# The QP layer (the only one with hand-tuned kernels) built for the compiler's default target,
# without SERVOWALK_NATIVE, as an installed package is: its tests must pass there too.
#   portable_build_test.sh SOURCE_DIR
set -euo pipefail
source=$1
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
cmake -S "$source" -B "$scratch" -DCMAKE_BUILD_TYPE=Release -DSERVOWALK_NATIVE=OFF \
  -DSERVOWALK_BUILD_BENCH=OFF -DSERVOWALK_BUILD_EXAMPLES=OFF >"$scratch/configure.log"
if grep -q -- "-march" "$scratch/compile_commands.json"; then
  echo "portable_build_test: a compile command holds -march" >&2
  exit 1
fi
cmake --build "$scratch" --target servowalk_qp_tests servowalk_qp_alglib_test -j "$(nproc)" \
  >"$scratch/build.log" 2>&1 || {
  grep -m5 error "$scratch/build.log" >&2
  exit 1
}
"$scratch/tests/qp/servowalk_qp_tests" --gtest_brief=1
"$scratch/tests/qp/servowalk_qp_alglib_test" --gtest_brief=1
