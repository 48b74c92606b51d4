# NESC check case 2 (NASA/TM-2015-218675, vol. II, Atmos_02): the brick dropped from 30 000 ft
# at the equator over the rotating WGS-84 ellipsoid with J2 gravitation, tumbling at inertial
# body rates (p, q, r) = (10, 20, 30) deg/s, with no aerodynamics (no damping, no drag). Checks
# the rotational equations (torque-free tumbling about three unequal axes).
name: nesc_case02_tumbling_brick_no_damping
description: "NESC case 2: tumbling brick without damping or drag, WGS-84 rotating, J2"
vehicle: ../../vehicles/nesc/brick_no_aero.yaml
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
