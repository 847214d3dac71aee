#!/usr/bin/env bash
# Installs the build tree BUILD into a temporary prefix, checks what the package holds, builds
# EXAMPLES (a standalone CMake project) against it with find_package(servowalk) and runs the
# example, which must not link MuJoCo.
#   install_test.sh BUILD EXAMPLES
set -euo pipefail
build=$1
examples=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
prefix=$scratch/prefix

fail() {
  echo "install_test: $*" >&2
  exit 1
}

cmake --install "$build" --prefix "$prefix" >/dev/null
config=$(find "$prefix" -name servowalkConfig.cmake)
[ -n "$config" ] || fail "no servowalkConfig.cmake under the prefix"
for header in control/visual_walking_controller.hpp wbc/controller.hpp model/model.hpp \
  qp/dual_active_set_solver.hpp; do
  [ -f "$prefix/include/servowalk/$header" ] || fail "header $header not installed"
done
for layer in sim perception app; do
  [ ! -e "$prefix/include/servowalk/$layer" ] || fail "the $layer layer (MuJoCo) was installed"
done
[ -f "$prefix/share/servowalk/robots/hrp4like/module.yaml" ] || fail "robots not installed"

cmake -S "$examples" -B "$scratch/build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$scratch/configure.log" 2>&1 ||
  fail "configuring examples/ failed: $(tail -5 "$scratch/configure.log")"
cmake --build "$scratch/build" -j "$(nproc)" >"$scratch/build.log" 2>&1 ||
  fail "building examples/ failed: $(grep -m5 error "$scratch/build.log")"
example=$scratch/build/embed_controller
if readelf -d "$example" | grep -qi mujoco; then
  fail "embed_controller links MuJoCo"
fi
# The example reads the robot from the installed package, not from the source tree.
grep -q "$prefix/share/servowalk/robots" "$scratch/build/CMakeCache.txt" ||
  grep -rq "$prefix/share/servowalk/robots" "$scratch/build/CMakeFiles" ||
  fail "the example does not use the installed robots"
"$example"
echo "install_test: installed, built and ran examples/ against $prefix"
