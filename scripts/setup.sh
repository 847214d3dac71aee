#!/usr/bin/env bash
# Installs the Debian packages servowalk needs (only those missing), then configures and
# builds it in Release under build/. Idempotent; used by main.sh, test.sh and CI.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev liburdfdom-dev libyaml-cpp-dev libcli11-dev
  libmujoco-dev libqhull-dev libosmesa6-dev
  libapriltag-dev libpng-dev libassimp-dev
  libgtest-dev libgmock-dev libbenchmark-dev libalglib-dev nlohmann-json3-dev jq
  python3-matplotlib ffmpeg
  python3-dev python3-numpy python3-pytest pybind11-dev
  # The Slurm campaign test starts daemons of its own (Debian starts none of Slurm's itself
  # without an /etc/slurm/slurm.conf).
  slurm-wlm munge
  # The replay viewer's tests open its pages in a real browser.
  chromium
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# Node.js and npm bundle the replay viewer (viewer/): Debian's, unless a Node.js with its npm
# is installed already.
if ! command -v npm >/dev/null; then
  missing=(nodejs npm)
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
# The viewer's npm packages, as its package-lock.json pins them (again when the lock changed).
viewer="$root/viewer"
if [ ! -f "$viewer/node_modules/.package-lock.json" ] ||
  [ "$viewer/package-lock.json" -nt "$viewer/node_modules/.package-lock.json" ]; then
  echo "setup: installing the viewer's npm packages"
  npm ci --prefix "$viewer" --no-audit --no-fund --loglevel=error >/dev/null
fi

jobs=$(nproc)
# For this machine's CPU: the scripts build and run here (a package for other machines is
# built without SERVOWALK_NATIVE, the default).
# The Python package is built for, and installed where looks, Debian's own python3 (another
# python3 earlier on PATH, a pyenv's say, would not have Debian's numpy).
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release -DSERVOWALK_NATIVE=ON \
  -DPython3_EXECUTABLE=/usr/bin/python3 "$@" >/dev/null
cmake --build "$root/build" -j "$jobs"
cmake --install "$root/build" --component python >/dev/null
