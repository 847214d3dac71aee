#!/usr/bin/env bash
# Builds servowalk (installing what it needs), runs the default scenario end to end and plots
# it (out/default/plots/*.png). Extra arguments go to `servowalk run` (for example
# --set duration=3). The exit code is the run's (0 success, 1 a criterion failed, 2 bad input).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out="$root/out/default"
bash "$root/scripts/setup.sh"
status=0
"$root/build/src/servowalk/app/servowalk" run "$root/scenarios/default.yaml" --out "$out" "$@" ||
  status=$?
if [ "$status" -ne 2 ]; then
  /usr/bin/python3 "$root/scripts/plot_run.py" "$out"
fi
exit "$status"
