# Walking sideways (to the left) at 0.1 m/s for 10 s, then stopping, in torque mode: the Herdt
# MPC plans the CoM and the footsteps, the lateral step weight (δ) moving each footstep toward
# the reference. Success: as walk_forward.yaml, on vy: no fall, no QP or MPC failure, the ZMP
# inside the support polygon, the mean lateral velocity over the last 6 s of the segment within
# 10 % of the reference, slip < 1 cm, the CoM within 1 cm of the soles' centre at the end, and
# the force-jump criterion. In position mode (--set mode=position) it fails that criterion at
# touchdown (docs/scenario.md, Walking). The other settings are walk_forward.yaml's, whose
# comments give their reasons. Schema: docs/scenario.md.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: torque                            # position | torque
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
  posture: {stiffness: 1.0, weight: 0.1}
tasks:
  walk:
    start: 0.5                          # s
    segments:
      - {velocity: [0.0, 0.1, 0.0], duration: 10.0, measure: 6.0}   # m/s, m/s, rad/s; s
    step_height: 0.05                   # m
    step_time: 0.8                      # s: 0.7 single + 0.1 double support
    mpc_period: 0.1                     # s
    horizon: 16                         # samples
    zmp_margin_x: 0.04                  # m, the MPC's ZMP margin along the sole
    zmp_margin_y: 0.02                  # m, across
    zmp_weight: 10.0                    # β, ZMP centring on the footsteps
    lateral_step_weight: 300.0          # δ, footsteps toward the sideways reference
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
