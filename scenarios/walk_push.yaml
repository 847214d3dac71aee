# Walking forward at 0.2 m/s when a 30 N lateral push lasting 0.1 s hits the torso (the force
# and its timing are the keys of tasks.walk.push). Success: the robot
# recovers and keeps walking: no fall, no QP or MPC failure, the ZMP (from the contact forces)
# inside the support polygon throughout, the mean forward velocity over the last 4 s of walking
# (after the push) within 10 % of the reference, each foot slipping less than 1 cm while in
# contact, and the CoM within 1 cm of the soles' centre at the end.
# Known open problem: in position mode the run fails the force-jump criterion at touchdown
# (docs/scenario.md, Walking); with --set mode=torque it meets every criterion.
# Schema: docs/scenario.md.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: position                          # position | torque
duration: 15.0                          # s: 0.5 standing, 10 walking, 2 steps to stop, centring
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
    segments:
      - {velocity: [0.2, 0.0, 0.0], duration: 10.0, measure: 4.0}   # m/s, m/s, rad/s; s
    push:
      force: [0.0, 30.0, 0.0]           # N, world frame: to the robot's left
      start: 4.0                        # s, in the single support on the right foot
      duration: 0.1                     # s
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
  max_velocity_error_ratio: 0.1
  max_foot_slip: 0.01                   # m
  max_final_com_offset: 0.01            # m
outputs:
  log: true
  scene: true
  progress: true
