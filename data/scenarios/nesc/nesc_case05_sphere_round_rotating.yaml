# NESC check case 5 (NASA/TM-2015-218675, vol. II, Atmos_05): as case 4 over a round Earth
# that rotates (omega = 7.292115e-5 rad/s). Checks the Earth-rotation terms.
name: nesc_case05_sphere_round_rotating
description: "NESC case 5: sphere with drag, round rotating Earth, 1/R^2"
vehicle: ../../vehicles/nesc/sphere.yaml
duration: 30 s
output_rate: 10
integrator: {method: rk4, step: 0.05}
environment:
  atmosphere: isa
  earth: {shape: sphere, rotating: true, gravity: inverse_square, radius: 20902255.199 ft}
geo_origin: {latitude: 0, longitude: 0, altitude: 0}
initial:
  position_g: [0, 30000 ft, 0]
  velocity_g: [0, 0, 0]
  rates_b: [10 deg/s, -30 deg/s, 20 deg/s]
