#!/usr/bin/env bash
# Tests scripts/plot_run.py. Usage: plot_run_test.sh SERVOWALK_BINARY SOURCE_DIR
#   (a) on a 1 s stand run: com_zmp.png and task_errors.png, and no walking plots;
#   (b) on a synthetic visual-servoing log: image_plane.png and visual_errors.png;
#   (c) exit status 2 on a missing DIR and on a missing column.
set -euo pipefail
servowalk=$1
plot_run="$2/scripts/plot_run.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "plot_run_test: FAIL: $*" >&2; exit 1; }

# Fails unless each named file is a non-empty PNG (by its magic bytes).
expect_png() {
  local file
  for file in "$@"; do
    [[ -s $file ]] || fail "$file missing or empty"
    [[ $(head -c 8 "$file" | od -An -tx1 | tr -d ' \n') == 89504e470d0a1a0a ]] \
      || fail "$file is not a PNG"
  done
}

# Fails unless plot_run.py exits with status 2 on DIR and names FILE on stderr.
expect_bad_input() {
  local dir=$1 file=$2 status=0
  "$plot_run" "$dir" >/dev/null 2>"$tmp/stderr" || status=$?
  [[ $status == 2 ]] || fail "exit status $status on $dir, expected 2"
  grep -q "$file" "$tmp/stderr" \
    || fail "the error on $dir does not name $file: $(cat "$tmp/stderr")"
}

# Writes DIR/log.csv (2 s, every column a visual-servoing run logs but COLUMN, gaze fields
# empty while the target is out of view) and DIR/summary.json.
write_visual_run() {
  /usr/bin/python3 - "$@" <<'PY'
import json, math, pathlib, sys
out = pathlib.Path(sys.argv[1])
dropped = sys.argv[2] if len(sys.argv) > 2 else None
out.mkdir(parents=True)
columns = (["time"] + [f"q_base_{c}" for c in ("x", "y", "z", "qx", "qy", "qz", "qw")]
           + ["q_J", "v_J", "tau_J"]
           + [f"{p}_{a}" for p in ("com", "zmp") for a in "xy"] + ["com_z", "zmp_margin"]
           + [f"{f}_f{a}" for f in ("left", "right") for a in "xyz"]
           + [f"com_ref_{a}" for a in "xyz"] + ["err_posture", "err_com"]
           + [f"err_{t}_{k}" for t in ("left_foot", "right_foot", "torso", "left_hand",
                                        "right_hand") for k in ("pos", "rot")]
           + ["qp_left_fz", "qp_right_fz", "qp_zmp_x", "qp_zmp_y", "qp_fallback", "tick_us"]
           + [f"{b}_{a}" for b in ("right_hand", "left_hand", "left_foot_ref",
                                   "right_foot_ref") for a in "xyz"]
           + ["gaze_u", "gaze_v", "gaze_desired_u", "gaze_desired_v", "gaze_error_px",
              "hand_error_pos", "hand_error_rot", "target_visible", "target_lost"]
           + [f"target_{w}_{a}" for w in ("est", "true") for a in "xyz"])
rows = []
for k in range(400):
    t = 0.005 * k
    decay = math.exp(-1.5 * t)
    in_view = not 120 <= k < 160
    u, v = 320 + 200 * decay * math.cos(3 * t), 240 - 150 * decay
    row = dict.fromkeys(columns, 0.0)
    row.update(time=t, q_base_qw=1.0, com_x=0.036, com_ref_x=0.036, com_z=0.7, com_ref_z=0.7,
               zmp_x=0.036, zmp_margin=0.11, left_fz=191.0, right_fz=191.0, qp_left_fz=191.0,
               qp_right_fz=191.0, qp_zmp_x=0.036, tick_us=60.0, err_posture=1e-3 * decay,
               err_com=2e-4 * decay, err_right_hand_pos=0.1 * decay,
               err_right_hand_rot=0.3 * decay, right_hand_x=0.3, right_hand_y=-0.2,
               left_hand_x=0.3, left_hand_y=0.2, left_foot_ref_x=0.037,
               left_foot_ref_y=0.085, right_foot_ref_x=0.037, right_foot_ref_y=-0.085,
               gaze_u=u if in_view else "", gaze_v=v if in_view else "",
               gaze_desired_u=320.0, gaze_desired_v=240.0,
               gaze_error_px=math.hypot(u - 320, v - 240), hand_error_pos=0.1 * decay,
               hand_error_rot=0.3 * decay, target_visible=int(in_view),
               target_lost=int(140 <= k < 170), target_est_x=0.5 + 0.01 * decay,
               target_est_y=-0.2, target_est_z=1.0, target_true_x=0.5, target_true_y=-0.2,
               target_true_z=1.0)
    rows.append(row)
kept = [c for c in columns if c != dropped]
with (out / "log.csv").open("w") as f:
    f.write(",".join(kept) + "\n")
    for row in rows:
        f.write(",".join(str(row[c]) for c in kept) + "\n")
summary = {"scenario": "synthetic_visual.yaml", "success": True, "walk": None,
           "visual": {"camera_width": 640, "camera_height": 480}}
(out / "summary.json").write_text(json.dumps(summary))
PY
}

# (a) a real run of the binary
"$servowalk" run "$2/scenarios/stand.yaml" --set duration=1 --set outputs.progress=false \
  --out "$tmp/stand" >/dev/null
"$plot_run" "$tmp/stand" >"$tmp/stand.out"
expect_png "$tmp/stand/plots/com_zmp.png" "$tmp/stand/plots/task_errors.png"
[[ $(wc -l <"$tmp/stand.out") == 2 ]] \
  || fail "stand: expected 2 files, got: $(cat "$tmp/stand.out")"
[[ ! -e $tmp/stand/plots/footsteps.png ]] || fail "stand: a footsteps plot for a run that stood"

# (b) a synthetic visual-servoing run
write_visual_run "$tmp/visual"
"$plot_run" "$tmp/visual" >"$tmp/visual.out"
expect_png "$tmp/visual/plots/image_plane.png" "$tmp/visual/plots/visual_errors.png"
"$plot_run" "$tmp/visual" --only image_plane >"$tmp/only.out"
[[ $(cat "$tmp/only.out") == "$tmp/visual/plots/image_plane.png" ]] \
  || fail "--only image_plane wrote: $(cat "$tmp/only.out")"

# (c) bad input
expect_bad_input "$tmp/missing" "$tmp/missing/log.csv"
write_visual_run "$tmp/no_column" gaze_desired_v
expect_bad_input "$tmp/no_column" gaze_desired_v
echo "plot_run_test: OK"
