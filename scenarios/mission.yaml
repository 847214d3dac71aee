# The mission (the main job of README.md and scripts/main.sh): the HRP-4-class robot starts in
# half-sitting; a target carrying an AprilTag stands 2 m away and 24 degrees to its right, its tag
# at hand height (0.95 m) and its face toward the robot. The head camera sees it; the gaze (IBVS)
# turns the head toward it and the coupling (Agravante & Chaumette's law, docs/scenario.md) turns
# and walks the robot toward it: forward speed k_v (t_x - reach_distance), yaw rate -k_theta
# theta_gaze (the target's bearing), bounded with their direction kept, braking near the goal. In
# the last steps the PBVS task starts placing the right palm beside the tag, and finishes once
# the robot stands, while the gaze keeps the tag centred.
# Image perception by default:
#   servowalk run scenarios/mission.yaml [--set perception.backend=ground_truth]
#   servowalk run scenarios/mission.yaml --set target.position=[2.0,0.5,0.95]
# (the camera, pitched 33 degrees down, sees a target 2 m away only below about 1 m).
# Success: final palm error under 2 cm and 5 degrees, gaze error under 10 px, no fall, no QP
# failure, the ZMP inside the support polygon throughout. Schema: docs/scenario.md.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: position                          # position | torque
duration: 25.0                          # s, simulated
physics:
  timestep: 0.001                       # s
  integrator: Euler                     # Euler | RK4 | implicit
control:
  period: 0.005                         # s, 200 Hz
initial:
  posture: half_sitting
controller:
  contact_ramp_time: 0.1                # s, one MPC period: the double support of a step
  # Posture weight 0.1 as in the walks (its damping drags the CoM off its plan at 10; see
  # walk_forward.yaml), which also lets the arm reach (reach_and_gaze.yaml).
  posture: {stiffness: 1.0, weight: 0.1}
target:                                 # the tag's frame: origin at its centre, z out of its face
  position: [1.8, -0.8, 0.95]           # m, world (the robot starts at the origin facing +x)
  # yaw: heading of the tagged face (rad); absent: the face looks toward the robot's start
  tag_size: 0.10                        # m, edge of the black square
  border: 0.025                         # m, white margin
perception:
  backend: image                        # image | ground_truth
  # Render size: the camera's (640 x 480). quad_decimate 2: AprilTag searches quads on a
  # half-size image while our corner refit stays at full size, so the pose keeps its accuracy
  # at a fraction of the detection time; min_white_black_diff 40: AprilTag's threshold skips
  # the floor checker's edges (38 grey levels) around the tag. latency_s 0.034, about a frame,
  # as a camera and its detector have: the drawing and the detection of a capture then overlap
  # the physics on the perception worker's thread (docs/perception.md).
  image: {rate_hz: 30, latency_s: 0.034, quad_decimate: 2, min_white_black_diff: 40}
  ground_truth: {rate_hz: 30, latency_s: 0.0, pixel_noise_px: 0.0}
  lost_after: 0.5                       # s without a detection: the target is lost
tasks:
  gaze:                                 # IBVS: the tag centre to the image centre
    start: 0.5                          # s
    stiffness: 10                       # 1/s^2
    weight: 500
  hand_pbvs:                            # PBVS: the right palm to target * grasp, once standing
    hand: right
    start: 0.5                          # s
    # In the target frame: 13 cm to the robot's right of the tag centre (beside the plate, so
    # the hand never hides the tag), 3 cm below it, 6 cm in front of its face; the palm
    # pitched down 60 degrees, as in reach_and_gaze.yaml.
    grasp: {position: [0.13, -0.03, 0.06], rpy_deg: [0, 30, 90]}
    stiffness: 10
    weight: 1000
  coupling:
    k_v: 0.5                            # 1/s
    # k_theta 3 k_v: the bound keeps (t_x, theta) proportional, so at k_theta = k_v the robot
    # would face the target only on arrival, walking past its side.
    k_theta: 1.5                        # 1/s
    t_x_limit: 0.4                      # m: at most 0.2 m/s forward
    theta_limit: 0.6                    # rad: at most 0.3 rad/s
    start_t_x: 0.15                     # m, walking starts beyond this (after reach_distance)...
    start_theta: 0.2                    # rad, ... or this gaze yaw
    stop_t_x: 0.03                      # m, and stops within this...
    stop_theta: 0.08                    # rad, ... and this
    reach_distance: 0.35                # m, forward distance of a comfortable reach from the CoM
    max_acceleration: 0.1               # m/s^2 on the walk's velocity reference
    max_yaw_acceleration: 0.2           # rad/s^2 (turning and slowing at once, unbounded, tips it)
    # A target not in view at the start is looked for: the head scans 1.1 rad either side, at the
    # standing view and 0.4 rad above it, then the body turns in place (left) at 0.45 rad/s (the
    # steps' largest relative yaw, 0.4 rad, allows 0.5), up to search_angle, and then it stands.
    search_yaw_rate: 0.45               # rad/s
    search_angle: 6.2832                # rad
  walk:                                 # the pattern generator (Herdt et al. 2010)
    start: 0.5                          # s
    step_height: 0.05                   # m
    step_time: 0.8                      # s: 0.7 single + 0.1 double support
    mpc_period: 0.1                     # s
    horizon: 16                         # samples
    zmp_margin_x: 0.04                  # m (walk_forward.yaml says why)
    zmp_margin_y: 0.02                  # m
    zmp_weight: 10.0                    # β, ZMP centring (see walk_forward.yaml)
    lateral_step_weight: 300.0          # δ, sideways footsteps (see walk_forward.yaml)
    com_feedback: model                 # model | measured | none
    # No re-anchoring: the mission has no push, and the servos' lag puts the simulated DCM 2-3 cm
    # behind the integrated one in fast turning walks; re-anchoring would then shift the model's
    # stance foot a centimetre off its footstep in a few ticks, which throws the QP's ZMP to the
    # sole's edge (docs/scenario.md, The robustness campaign).
    reanchor_dcm_error: 0.0             # m
criteria:
  max_hand_position_error: 0.02         # m
  max_hand_orientation_error: 0.0873    # rad (5 degrees)
  max_gaze_error_px: 10.0               # px
  max_settling_time: 25.0               # s: the errors count at the end of the run
  min_zmp_margin: 0.0                   # m
  max_qp_failures: 0
  max_foot_slip: 0.01                   # m
  max_final_com_offset: 0.02            # m, the reach leans the body
  # Not a mission criterion: the walk's force steps as a foot takes or sheds its load (an open
  # problem in position mode: the sole lands off flat and slaps down; docs/scenario.md, Walking) are
  # reported in the summary (max_contact_force_step_n) but do not fail the mission.
  force_jump_tolerance: 1000.0          # N
outputs:
  log: true
  scene: true
  progress: true
  video: true                           # video.mp4 from an external camera (25 fps, 640 x 480)
  screenshots: true                     # screenshot_external.png, screenshot_head.png at the end
