# NESC check case 9 (NASA/TM-2015-218675, vol. II, Atmos_09): sphere with C_D = 0.1 fired from
# sea level at the equator eastward at 45 deg elevation, 1000 ft/s east and 1000 ft/s up
# (relative to the Earth), over the rotating WGS-84 ellipsoid with J2 gravitation; zero body
# rate relative to the launch platform (the Earth). Checks the translational equations
name: nesc_case09_eastward_cannonball
description: "NESC case 9: eastward cannonball, WGS-84 rotating, J2"
vehicle: ../../vehicles/nesc/sphere.yaml
duration: 30 s
output_rate: 10
integrator: {method: rk4, step: 0.1}
environment: {atmosphere: isa, earth: wgs84}
geo_origin: {latitude: 0, longitude: 0, altitude: 0}
initial:
  position_g: [0, 0, 0]
  velocity_g: [0, 1000 ft/s, 1000 ft/s]
  attitude: {psi: -90 deg}     # nose east (GOST yaw is positive nose left)
  rates_b: [0, 0, 0]
  rates_relative_to: earth
