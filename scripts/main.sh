#!/usr/bin/env bash
# Builds servowalk (installing what it needs) and runs the default scenario end to end.
# Extra arguments go to `servowalk run` (for example --set duration=3).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$root/scripts/setup.sh"
"$root/build/src/servowalk/app/servowalk" run "$root/scenarios/default.yaml" \
  --out "$root/out/default" "$@"
