# CoM sway: a 4 cm lateral sinusoid at 0.5 Hz in double support, faded in and out over one period;
# RMS tracking error of the measured CoM under 5 mm and the ZMP (from MuJoCo's contact forces)
# inside the feet throughout. Schema: docs/scenario.md.
robot: ../robots/hrp4like/module.yaml   # robot module, relative to this file
mode: position                          # position | torque
duration: 8.0                           # s, simulated
physics:
  timestep: 0.001                       # s
  integrator: Euler                     # Euler | RK4 | implicit
control:
  period: 0.005                         # s, 200 Hz
initial:
  posture: half_sitting
tasks:
  com_sway:
    amplitude: 0.04                     # m, peak
    frequency: 0.5                      # Hz
    axis: y                             # lateral
    start: 0.5                          # s
    duration: 7.0                       # s, fades included: 3 full-amplitude periods
    fade: 2.0                           # s, minimum-jerk amplitude envelope at each end
criteria:
  max_com_drift: 0.1                    # m, the sway moves the CoM on purpose
  settle_time: 0.5                      # s
  min_zmp_margin: 0.0                   # m, ZMP inside the feet at every tick
  max_com_rms_error: 0.005              # m
  max_qp_failures: 0
outputs:
  log: true
  scene: true
  progress: true
