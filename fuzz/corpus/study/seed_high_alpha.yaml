# Paper 001 (Zakharov & Leonov): longitudinal motion at high angle of attack.
# `fdyn run data/studies/high_alpha.yaml --out DIR` writes the CSV/JSON of Figs. 5-16.
study: high_alpha
description: Su-27-class fighter, balanced level flight B, perturbed runs to C, the Cobra, linearization
vehicle: data/vehicles/su27_high_alpha.yaml
# Paper: density by eq. (18), gravity by eq. (8) at the height of the start of the manoeuvre.
environment:
  atmosphere: paper001
  gravity: {model: inverse_square, height: initial}
# Point B: the paper's initial trim (solved for alpha, phi, thrust).
trim:
  speed: 138 m/s
  height: 5000 m
  alpha_guess: 5 deg
  phi_guess: 0 deg
  thrust_guess: 20000 N
# Point C: found as the equilibrium at B's phi and thrust near the paper's values.
equilibrium_guess: {speed: 69 m/s, alpha: 40 deg, theta: 15 deg}
integrator: {method: dopri5, rtol: 1.0e-9, atol: 1.0e-9, max_step: 0.05}
output_step: 0.05 s
duration: 60 s
perturbed_alpha0: 6.5 deg      # Fig. 7
perturbed_speed0: 137 m/s      # Fig. 8
# Fig. 6: programmed stabilizer deflection (relative to the trim value phi_B), thrust held.
cobra:
  duration: 20 s
  t:   [0, 0.5, 1.0, 2.5, 3.0, 4.5, 5.5, 7.0, 20]
  phi: [0, 0,   -25, -25, 10,  10,  -20, -3,  -3]
linear:                         # Figs. 12-14
  duration: 20 s
  delta_theta: 5.7 deg
  compare_delta_theta: [0.1, 1, 5.7, 15, 30]
balance_curve: {alpha_from: -10 deg, alpha_to: 120 deg, step: 0.25 deg}
