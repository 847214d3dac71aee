# A campaign over the mission: the mission of mission.yaml with ground-truth perception, the tagged
# target placed at 8 places: a 2 x 2 grid (two positions, each with its face turned 3.0 or 3.3 rad,
# i.e. within about 8 degrees of facing back along -x) and 4 random positions drawn within x 1.3 -
# 2.0 m, y -0.6 - 0.6 m, z 0.9 - 0.98 m, their face toward the robot's start (the head camera,
# pitched 33 degrees down, sees a target 2 m away only below about 1 m). Runs: 0-3 the grid, 4-7
# the random ones.
#   servowalk campaign scenarios/campaign_mission.yaml [--jobs J] [--shard i/N]
#   servowalk campaign scenarios/campaign_mission.yaml --merge      # after all N shards
# Outputs in out/campaign_campaign_mission/ (table.csv, summary.json, runs/<k>/). Logs, scenes,
# video and screenshots are off for speed and disk; re-run one row with its log by giving its
# overrides to `servowalk run scenarios/mission.yaml --set ...`. Schema: docs/scenario.md.
scenario: mission.yaml                  # relative to this file
set:                                    # given to every run, before the run's own overrides
  - perception.backend=ground_truth
  - outputs.log=false
  - outputs.scene=false
  - outputs.video=false
  - outputs.screenshots=false
grid:                                   # cartesian product, the first key varying slowest
  target.position: ["[1.6, -0.5, 0.95]", "[1.9, 0.4, 0.92]"]   # m, world
  target.yaw: ["3.0", "3.3"]            # rad, heading of the tag's face
random:
  count: 4
  seed: 1                               # run k draws from mt19937_64(seed * 1000003 + k)
  keys:
    target.position: {min: [1.3, -0.6, 0.9], max: [2.0, 0.6, 0.98]}
