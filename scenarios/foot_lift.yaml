# Lifting the right foot 5 cm and putting it back: the CoM moves over the left sole, the right
# contact's force bound ramps out, the sole rises 5 cm, holds, comes back down, its contact ramps
# in, and the CoM returns. Success: no fall, no QP failure, and no foot's measured normal force
# changes over one control tick by more than the contact ramp allows plus
# criteria.force_jump_tolerance. Schema: docs/scenario.md.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: position                          # position | torque
duration: 8.5                           # s, simulated: the lift ends at 6.7 s, then it stands
physics:
  timestep: 0.001                       # s
  integrator: Euler                     # Euler | RK4 | implicit
control:
  period: 0.005                         # s, 200 Hz
initial:
  posture: half_sitting
controller:
  contact_ramp_time: 0.1                # s: a landing bound 0 -> m g, a release 1.5 m g -> 0
tasks:
  foot_lift:
    foot: right
    height: 0.05                        # m
    start: 0.5                          # s
    shift_time: 1.5                     # s, CoM over the left sole (and back)
    lift_time: 1.0                      # s, up (and down)
    hold_time: 1.0                      # s in the air
    support_offset: 0.0                 # m, CoM target beside the support sole's centre
criteria:
  max_com_drift: 0.2                    # m, the CoM moves over the support foot on purpose
  settle_time: 0.5                      # s
  min_zmp_margin: 0.0                   # m
  force_jump_tolerance: 10.0            # N per tick above the ramp's allowance (see docs/scenario.md)
  max_qp_failures: 0
outputs:
  log: true
  scene: true
  progress: true
