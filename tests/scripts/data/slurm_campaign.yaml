# A small campaign for slurm_campaign_test.sh: the mission with ground-truth perception (no log,
# scene, video or screenshots), the target at 3 places (runs 0-2, which succeed) and a run cut
# to 2 s (run 3, which fails a criterion: its shard exits 1 and the merge must still run).
scenario: ../../../scenarios/mission.yaml
set:
  - perception.backend=ground_truth
  - outputs.log=false
  - outputs.scene=false
  - outputs.video=false
  - outputs.screenshots=false
grid:
  target.position: ["[1.6, -0.5, 0.95]", "[1.9, 0.4, 0.92]", "[1.4, 0.2, 0.9]"]
runs:
  - ["duration=2"]
