# The robustness campaign's image subset: campaign_robustness.yaml's random placements (range
# 0.6 - 3.5 m, any bearing, 0.75 - 1.1 m high, each target moving at up to 0.07 m/s along x and y
# for 10 s from 2 s), 20 of them, seen through the head camera's rendered images and AprilTag
# (mission.yaml's image perception) instead of ground truth.
#   servowalk campaign scenarios/campaign_robustness_images.yaml [--jobs J] [--shard i/N]
# Outputs in out/campaign_campaign_robustness_images/; results in docs/scenario.md (The
# robustness campaign). Schema: docs/scenario.md.
scenario: mission.yaml                  # relative to this file
set:                                    # given to every run, before the run's own overrides
  - perception.backend=image
  - duration=40
  - criteria.max_settling_time=40       # the errors count at the end of the run, as in mission.yaml
  - outputs.log=false
  - outputs.scene=false
  - outputs.video=false
  - outputs.screenshots=false
  - "target={polar: [2.0, 0.0, 0.95], tag_size: 0.10, border: 0.025, motion: {velocity: [0, 0, 0], start: 2, duration: 10}}"
random:
  count: 20
  seed: 2                               # run k draws from mt19937_64(seed * 1000003 + k)
  keys:
    target.polar: {min: [0.6, -3.1416, 0.75], max: [3.5, 3.1416, 1.1]}
    target.motion.velocity: {min: [-0.07, -0.07, 0.0], max: [0.07, 0.07, 0.0]}
