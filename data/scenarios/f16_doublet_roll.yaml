# F-16 (NASA TP-1538 tables) from a level-flight trim at 200 m/s, 3 km: an elevator doublet
# (short period and phugoid excited), then an aileron pulse (roll, then spiral/Dutch roll).
# The inputs are increments on the trim controls (`about: initial`). Open loop: no autopilot.
name: f16_doublet_roll
description: "F-16 from trim: elevator doublet at 1 s, aileron roll at 10 s (open loop)"
vehicle: ../vehicles/f16_tabulated.yaml
duration: 20 s
output_rate: 50
integrator: {method: rk4, step: 0.005}
environment: {atmosphere: isa, gravity: constant}
initial:
  position_g: [0, 3000, 0]
  trim: {speed: 200 m/s, height: 3000 m}
inputs:
  delta_e: {t: [0, 1, 1.05, 2, 2.05, 3, 3.05], value: [0, 0, -2, -2, 2, 2, 0], about: initial}
  delta_a: {t: [0, 10, 10.05, 11, 11.05], value: [0, 0, 5, 5, 0], about: initial}
metrics:
  - {name: trim_alpha, of: alpha, stat: initial}
  - {name: pitch_rate_peak, of: omega_z, stat: max_abs, to: 8}
  - {name: alpha_range_doublet, of: alpha, stat: range, to: 8}
  - {name: load_factor_max, of: n_y, stat: max, to: 8, limit: {max: 9}}
  - {name: roll_rate_peak, of: omega_x, stat: max_abs, from: 10}
  - {name: bank_after_roll, of: gamma, stat: final}
  - {name: height_change, of: y_g, stat: drop}
  - {name: speed_final, of: V, stat: final, limit: {min: 150, max: 250}}
