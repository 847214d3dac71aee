# Turning in place at 0.3 rad/s for 6 s, then stopping: the pattern generator plans the feet's yaws
# first (within 0.4 rad between the feet), then the CoM and the footsteps; the torso's yaw follows
# the heading. Success: no fall, no QP or MPC failure, the heading rate (the measured torso's yaw)
# over the last 4.8 s (three gait cycles) within 10 % of the reference, each foot slipping less than
# 1 cm while in contact, the CoM within 1 cm of the soles' centre at the end, and the ZMP inside the
# support polygon. Known open problem: in position mode the run fails the force-jump criterion
# at touchdown (docs/scenario.md, Walking); with --set mode=torque it meets every criterion.
# Schema: docs/scenario.md.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: position                          # position | torque
duration: 11.0                          # s: 0.5 standing, 6 turning, 2 steps to stop, centring
physics:
  timestep: 0.001                       # s
  integrator: Euler                     # Euler | RK4 | implicit
control:
  period: 0.005                         # s, 200 Hz
initial:
  posture: half_sitting
controller:
  contact_ramp_time: 0.1                # s, one MPC period: the double support of a step
  posture: {stiffness: 1.0, weight: 0.1}  # see walk_forward.yaml
tasks:
  walk:
    start: 0.5                          # s
    segments:
      - {velocity: [0.0, 0.0, 0.3], duration: 6.0, measure: 4.8}   # m/s, m/s, rad/s; s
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
