# The target lost in the middle of a run: the scene of reach_and_gaze.yaml, and from 1.0 s to 2.5 s,
# while the palm is still on its way, the target is out of the camera's sight (moved 5 m behind the
# robot; the ground truth the errors are measured against stays where it was). Perception stops
# delivering it; after perception.lost_after (0.5 s) the tracker declares it lost; the tasks keep
# its last estimate, so the robot goes on smoothly to where it last saw the target and holds there.
# When the target comes back the servoing resumes. The summary reports visual.lost_time_s and
# lost_events. Success: as reach_and_gaze. Schema: docs/scenario.md.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: position                          # position | torque
duration: 8.0                           # s, simulated
physics:
  timestep: 0.001                       # s
  integrator: Euler                     # Euler | RK4 | implicit
control:
  period: 0.005                         # s, 200 Hz
initial:
  posture: half_sitting
# The posture task's weight is lowered from 10 to 1 and the visual tasks' stiffness raised from
# mc_rtc's 2 to 10: with mc_rtc's values the posture (half-sitting, arms down) holds the palm
# centimetres short of its goal.
controller:
  posture: {stiffness: 1, weight: 1}
target:                                 # the tag's frame: origin at its centre, z out of its face
  position: [0.45, -0.08, 1.15]         # m, world (the robot stands at the origin facing +x)
  rpy_deg: [90, 0, -90]                 # the tagged face looks back at the robot (-x)
  tag_size: 0.10                        # m, edge of the black square
  border: 0.025                         # m, white margin
  hidden: {start: 1.0, duration: 1.5}   # s: out of the camera's sight
perception:
  backend: ground_truth                 # ground_truth | image
  ground_truth: {rate_hz: 30, latency_s: 0.0, pixel_noise_px: 0.0}
  image: {rate_hz: 30, latency_s: 0.0}  # render size: the camera's (640 x 480)
  lost_after: 0.5                       # s without a detection: the target is lost
tasks:
  gaze:                                 # IBVS: the tag centre to the image centre
    start: 0.5                          # s
    stiffness: 10                       # 1/s^2
    weight: 500
  hand_pbvs:                            # PBVS: the right palm to target * grasp
    hand: right
    start: 0.5                          # s
    # In the target frame: 17 cm below the tag centre, 8 cm in front of its face, 4 cm to the
    # robot's right; the palm pitched down 60 degrees in the world (a forearm reaching forward).
    grasp: {position: [0.04, -0.17, 0.08], rpy_deg: [0, 30, 90]}
    stiffness: 10
    weight: 1000
criteria:
  max_hand_position_error: 0.01         # m
  max_hand_orientation_error: 0.0524    # rad (3 degrees)
  max_gaze_error_px: 3.0                # px
  max_settling_time: 5.0                # s after the tasks' start
  max_com_drift: 0.03                   # m, the reach leans the body a little
outputs:
  log: true
  scene: true
  progress: true
