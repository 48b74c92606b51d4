# NESC check case 3 (NASA/TM-2015-218675, vol. II, Atmos_03): the brick dropped from 30 000 ft
# at the equator over the rotating WGS-84 ellipsoid with J2 gravitation, tumbling at inertial
# body rates (p, q, r) = (10, 20, 30) deg/s, with the DAVE-ML aerodynamic rate damping and no
# drag. Checks the inertial coupling of the rotational equations.
name: nesc_case03_tumbling_brick
description: "NESC case 3: tumbling brick with aerodynamic damping, WGS-84 rotating, J2"
vehicle: ../../vehicles/nesc/brick.yaml
duration: 30 s
output_rate: 10
integrator: {method: rk4, step: 0.01}
environment: {atmosphere: isa, earth: wgs84}
geo_origin: {latitude: 0, longitude: 0, altitude: 0}
initial:
  position_g: [0, 30000 ft, 0]
  velocity_g: [0, 0, 0]
  # GOST body rates (omega_x, omega_y, omega_z) = (p, -r, q) of the NED (p, q, r).
  rates_b: [10 deg/s, -30 deg/s, 20 deg/s]
