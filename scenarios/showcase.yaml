# A short showcase of the standing whole-body controller (the main job is mission.yaml). The
# HRP-4-class robot stands in half-sitting under the whole-body controller (acceleration-
# resolved QP, position mode: the integrated joint positions drive the joint servos), sways
# its CoM 3 cm sideways at 0.5 Hz while its right palm reaches two points in front of it.
# Schema: docs/scenario.md.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: position                          # position | torque
duration: 8.0                           # s, simulated
physics:
  timestep: 0.001                       # s
  integrator: Euler                     # Euler | RK4 | implicit
control:
  period: 0.005                         # s, a whole multiple of physics.timestep (200 Hz)
initial:
  posture: half_sitting
controller:
  hand: {stiffness: 100, weight: 1000}  # the reaching palm's pose task
tasks:
  com_sway:
    amplitude: 0.03                     # m, peak
    frequency: 0.5                      # Hz
    axis: y
    start: 0.5                          # s
    duration: 6.0                       # s, fades included
    fade: 2.0                           # s
  reach:
    hand: right
    start: 1.0                          # s
    move_time: 1.5                      # s
    targets:                            # world frame, m
      - {position: [0.30, -0.22, 0.80], duration: 3.0}
      - {position: [0.24, -0.24, 0.68], duration: 3.0}
criteria:
  max_com_drift: 0.1                    # m, the sway moves the CoM on purpose
  settle_time: 0.5                      # s
  min_zmp_margin: 0.0                   # m, the ZMP stays inside the support polygon
  max_com_rms_error: 0.005              # m, CoM tracking over the sway
  max_reach_position_error: 0.005       # m
  max_reach_orientation_error: 0.0349   # rad (2 degrees)
  max_qp_failures: 0
outputs:
  log: true                             # log.csv
  scene: true                           # scene.xml, the generated MuJoCo scene
  progress: true                        # progress line on stdout
