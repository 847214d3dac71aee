#!/usr/bin/env bash
# Builds servowalk (installing what it needs), runs the mission (scenarios/mission.yaml) end to
# end, plots it (out/mission/plots/*.png) and writes its replay (out/mission/replay.html). Extra
# arguments go to `servowalk run` (for example --set perception.backend=ground_truth). The exit
# code is the run's (0 success, 1 a criterion failed, 2 bad input).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out="$root/out/mission"
bash "$root/scripts/setup.sh"
status=0
"$root/build/src/servowalk/app/servowalk" run "$root/scenarios/mission.yaml" --out "$out" "$@" ||
  status=$?
if [ "$status" -ne 2 ]; then
  /usr/bin/python3 "$root/scripts/plot_run.py" "$out"
  "$root/build/src/servowalk/app/servowalk" view "$out"
fi
exit "$status"
