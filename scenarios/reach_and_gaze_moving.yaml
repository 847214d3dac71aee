# A target moving slowly within reach: the scene of reach_and_gaze.yaml, and from 3 s to 8 s the
# target slides 10 cm to the robot's left at 2 cm/s, then stops. The gaze and the palm follow it;
# the tracker's velocity estimate (a 0.3 s low-pass) feeds both tasks forward. Success: the same
# bounds as reach_and_gaze for the hand; for the gaze, 12 px while the target moves: one velocity
# time constant of motion (0.3 s x 2 cm/s = 6 mm, 9.5 px at the tag's 0.35 m depth) beyond the
# static 3 px. `max_settling_time` is the time after which the tracking errors must stay within
# these bounds. Schema: docs/scenario.md.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: position                          # position | torque
duration: 10.0                          # s, simulated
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
  motion: {velocity: [0.0, 0.02, 0.0], start: 3.0, duration: 5.0}  # m/s, world; s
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
  max_gaze_error_px: 12.0               # px, while moving (see above)
  max_settling_time: 5.0                # s after the tasks' start
  max_com_drift: 0.03                   # m, the reach leans the body a little
outputs:
  log: true
  scene: true
  progress: true
