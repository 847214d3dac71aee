# Right-hand reaching: the right palm visits five fixed points around the body, within arm's reach,
# 3 s each (1.5 s minimum-jerk move, then hold), in double support. Success: at the end of each 3 s
# window the measured palm is within 5 mm and 2 degrees of the target, no fall. The robot stands at
# the world origin facing +x; its right palm starts at about (0.134, -0.267, 0.649) m. Schema:
# docs/scenario.md.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: position                          # position | torque
duration: 16.0                          # s, simulated: 0.5 s start + 5 x 3 s + 0.5 s
physics:
  timestep: 0.001                       # s
  integrator: Euler                     # Euler | RK4 | implicit
control:
  period: 0.005                         # s, 200 Hz
initial:
  posture: half_sitting
controller:
  hand: {stiffness: 100, weight: 1000}  # the reaching palm's pose task
tasks:
  reach:
    hand: right
    start: 0.5                          # s
    move_time: 1.5                      # s of minimum-jerk motion at the start of each target
    targets:                            # world frame, m; rpy_deg: roll, pitch, yaw of the palm (default: its initial orientation)
      - {position: [0.30, -0.22, 0.80], duration: 3.0}                         # in front, chest height
      - {position: [0.24, -0.30, 0.90], rpy_deg: [0, -30, 0], duration: 3.0}   # up and out
      - {position: [0.10, -0.42, 0.75], rpy_deg: [-20, 0, 0], duration: 3.0}    # to the side
      - {position: [0.28, -0.05, 0.72], rpy_deg: [0, 0, 20], duration: 3.0}     # in front of the belly
      - {position: [0.24, -0.24, 0.68], duration: 3.0}                         # low in front
criteria:
  max_com_drift: 0.02                   # m, the arm's motion moves the CoM a little
  settle_time: 0.5                      # s
  min_zmp_margin: 0.0                   # m
  max_reach_position_error: 0.005       # m
  max_reach_orientation_error: 0.0349   # rad (2 degrees)
  max_qp_failures: 0
outputs:
  log: true
  scene: true
  progress: true
