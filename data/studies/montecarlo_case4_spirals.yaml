# Monte Carlo study of paper 000, flight case 4 (climbing spirals, left then right) in light Dryden
# turbulence: how often the autopilot meets the case's limits when the take-off mass, the centre
# of mass and the turbulence vary. Not in the paper.
#
# Dispersions (estimates, as in montecarlo_case5_hover_climb.yaml): mass 2085 kg +/- 3 % (1 sigma)
# cut at +/- 10 %; CG 28 % MAC +/- 2 % MAC cut at 24-32 % MAC; a fresh turbulence seed per run.
# Limits: those of data/scenarios/tiltrotor_case4_spirals_extended.yaml (the still-air case; the extended law).
# 200 runs of 215 s: 200 s of CPU (measured, 2 threads; docs/montecarlo.md).
study: montecarlo
name: montecarlo_case4_spirals
description: "Paper 000 case 4 in light turbulence: 200 runs with dispersed mass, CG and turbulence seed"
scenario: ../scenarios/tiltrotor_case4_spirals_extended_turbulence.yaml
runs: 200
dispersions:
  seed: 4
  fields:
    - {path: vehicle.mass.mass, name: mass, truncated_normal: {sigma: 3%, min: 90%, max: 110%}}
    - {path: vehicle.mass.cg_percent_mac, name: cg_percent_mac, truncated_normal: {sigma: 2, min: 24, max: 32}}
    - {path: disturbances.turbulence.seed, name: turbulence_seed, seed: true}
metrics:
  - {name: bank_error_left, of: bank_err, stat: max_abs, from: 25, to: 99, limit: {max: 0.5}}
  - {name: bank_error_right, of: bank_err, stat: max_abs, from: 125, to: 199, limit: {max: 0.5}}
  - {name: height_error_left, of: H_err, stat: max_abs, from: 25, to: 99, limit: {max: 3}}
  - {name: height_error_right, of: H_err, stat: max_abs, from: 125, to: 199, limit: {max: 3}}
  - {name: speed_error_left, of: V_err, stat: max_abs, from: 25, to: 99, limit: {max: 2}}
  - {name: speed_error_right, of: V_err, stat: max_abs, from: 125, to: 199, limit: {max: 2}}
  - {name: speed_error_all, of: V_err, stat: max_abs}
  - {name: turn_rate_ratio_left, of: turn_rate_ratio, stat: mean, from: 25, to: 99, limit: {min: 0.97, max: 1.03}}
  - {name: turn_rate_ratio_right, of: turn_rate_ratio, stat: mean, from: 125, to: 199, limit: {min: 0.97, max: 1.03}}
  - {name: height_gain, of: y_g, stat: rise}
  - {name: peak_power, of: power_total, stat: max, limit: {max: 800}}
  - {name: saturation_time, of: sat_time, stat: final}
