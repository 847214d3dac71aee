# A velocity reference that changes every 2 s through forward, turning in place, walking while
# turning, backward and sideways walking, then stops. Success: no fall, no QP or MPC failure, the
# ZMP (from the contact forces) inside the support polygon, each foot slipping less than 1 cm while
# in contact, and the CoM within 1 cm of the soles' centre at the end. The segments are too short
# for the velocity criterion (a step lasts 0.8 s and the generator needs about a step to change its
# pace), so each segment's mean velocity is reported but its bound is off here; walk_forward.yaml
# and walk_turn.yaml check the tracking. Schema: docs/scenario.md.
# Known open problem: in position mode the run fails the force-jump criterion at touchdown
# (docs/scenario.md, Walking); with --set mode=torque it meets every criterion.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: position                          # position | torque
duration: 17.0                          # s: 0.5 standing, 12 walking, 2 steps to stop, centring
physics:
  timestep: 0.001                       # s
  integrator: Euler                     # Euler | RK4 | implicit
control:
  period: 0.005                         # s, 200 Hz
initial:
  posture: half_sitting
controller:
  contact_ramp_time: 0.1                # s, one MPC period: the double support of a step
  posture: {stiffness: 1.0, weight: 0.1}  # walk_forward.yaml says why
tasks:
  walk:
    start: 0.5                          # s
    segments:                           # [vx m/s, vy m/s, yaw rate rad/s] in the walking frame
      - {velocity: [0.2, 0.0, 0.0], duration: 2.0}     # forward
      - {velocity: [0.0, 0.0, 0.3], duration: 2.0}     # turning in place, left
      - {velocity: [0.15, 0.0, 0.2], duration: 2.0}    # forward while turning
      - {velocity: [-0.1, 0.0, 0.0], duration: 2.0}    # backward
      - {velocity: [0.0, 0.1, 0.0], duration: 2.0}     # sideways, left
      - {velocity: [0.1, 0.0, -0.2], duration: 2.0}    # forward while turning right
    step_height: 0.05                   # m
    step_time: 0.8                      # s: 0.7 single + 0.1 double support
    mpc_period: 0.1                     # s
    horizon: 16                         # samples
    zmp_margin_x: 0.04                  # m (walk_forward.yaml says why)
    zmp_margin_y: 0.02                  # m
    zmp_weight: 10.0                    # β, ZMP centring (see walk_forward.yaml)
    lateral_step_weight: 300.0          # δ, sideways footsteps (see walk_forward.yaml)
    com_feedback: model                 # model | measured | none
criteria:
  min_zmp_margin: 0.0                   # m
  max_qp_failures: 0
  max_velocity_error_ratio: 10.0        # off: the segments are shorter than the pace changes
  max_foot_slip: 0.01                   # m
  max_final_com_offset: 0.01            # m
outputs:
  log: true
  scene: true
  progress: true
