# NESC check case 4 (NASA/TM-2015-218675, vol. II, Atmos_04): sphere with C_D = 0.1 dropped
# from 30 000 ft over a round, non-rotating Earth (radius 20 902 255.199 ft) with inverse-square
# gravitation (GM = 3.986004418e14 m^3/s^2), tumbling at inertial body rates
# (p, q, r) = (10, 20, 30) deg/s (NED body axes). Checks gravitation and integration.
name: nesc_case04_sphere_round_fixed
description: "NESC case 4: sphere with drag, round non-rotating Earth, 1/R^2"
vehicle: ../../vehicles/nesc/sphere.yaml
duration: 30 s
output_rate: 10
integrator: {method: rk4, step: 0.05}
environment:
  atmosphere: isa
  earth: {shape: sphere, rotating: false, gravity: inverse_square, radius: 20902255.199 ft}
geo_origin: {latitude: 0, longitude: 0, altitude: 0}
initial:
  position_g: [0, 30000 ft, 0]
  velocity_g: [0, 0, 0]
  # GOST body rates (omega_x, omega_y, omega_z) = (p, -r, q) of the NED (p, q, r).
  rates_b: [10 deg/s, -30 deg/s, 20 deg/s]
