# The robustness campaign: the mission of mission.yaml (ground-truth perception, 40 s) with the
# tagged target anywhere around the robot: 112 placements, in polar coordinates from the robot's
# start (target.polar: range, bearing from +x, height; the face toward the start).
# - Runs 0-11, a grid of still targets: near and low, far and high, beside and behind.
# - Runs 12-111, random: range 0.6 - 3.5 m, any bearing (behind included), 0.75 - 1.1 m high,
#   each moving at a random constant velocity of up to 0.07 m/s along x and y (up to 0.099 m/s)
#   for 10 s from 2 s, then still.
# Most start out of the head camera's view (60 degrees wide, pitched 33 degrees down): the
# search scans with the head, then turns the body.
#   servowalk campaign scenarios/campaign_robustness.yaml [--jobs J] [--shard i/N]
#   servowalk campaign scenarios/campaign_robustness.yaml --merge      # after all N shards
# Outputs in out/campaign_campaign_robustness/ (table.csv, summary.json, runs/<k>/); plot with
#   python3 scripts/plot_campaign.py out/campaign_campaign_robustness
# Its results are in docs/scenario.md (The robustness campaign). Schema: docs/scenario.md.
scenario: mission.yaml                  # relative to this file
set:                                    # given to every run, before the run's own overrides
  - perception.backend=ground_truth
  - duration=40
  - criteria.max_settling_time=40       # the errors count at the end of the run, as in mission.yaml
  - outputs.log=false
  - outputs.scene=false
  - outputs.video=false
  - outputs.screenshots=false
  - "target={polar: [2.0, 0.0, 0.95], tag_size: 0.10, border: 0.025, motion: {velocity: [0, 0, 0], start: 2, duration: 10}}"
grid:                                   # the still targets: [range m, bearing rad, height m]
  target.polar: ["[0.6, 0.0, 0.75]", "[0.8, -1.2, 0.8]", "[0.9, 1.6, 1.1]", "[1.2, 3.1416, 0.9]",
                 "[1.5, -2.4, 0.75]", "[2.0, 2.4, 1.0]", "[2.5, -0.9, 0.95]", "[2.8, 0.0, 1.1]",
                 "[3.0, 0.5, 0.75]", "[3.2, -3.0, 1.05]", "[3.5, 1.2, 0.9]", "[3.5, 0.0, 1.1]"]
random:
  count: 100
  seed: 1                               # run k draws from mt19937_64(seed * 1000003 + k)
  keys:
    target.polar: {min: [0.6, -3.1416, 0.75], max: [3.5, 3.1416, 1.1]}
    target.motion.velocity: {min: [-0.07, -0.07, 0.0], max: [0.07, 0.07, 0.0]}
