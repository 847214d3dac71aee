# Standing still in half-sitting under the whole-body controller: 10 s, no fall, CoM drift
# under 5 mm. `mode` is position or torque (--set mode=torque).
# Schema: docs/scenario.md.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: position                          # position: servos; torque: QP torques + drive impedance
duration: 10.0                          # s, simulated
physics:
  timestep: 0.001                       # s
  integrator: Euler                     # Euler | RK4 | implicit
control:
  period: 0.005                         # s, a whole multiple of physics.timestep (200 Hz)
initial:
  posture: half_sitting
criteria:
  max_com_drift: 0.005                  # m, CoM distance from where it stood after settle_time
  settle_time: 0.5                      # s
  min_zmp_margin: 0.0                   # m, the ZMP stays inside the support polygon
  fall_com_height_ratio: 0.6            # fell when the CoM drops below 60 % of its start height
  max_qp_failures: 0
outputs:
  log: true                             # log.csv
  scene: true                           # scene.xml, the generated MuJoCo scene
  progress: true                        # progress line on stdout
