# NESC check case 10 (NASA/TM-2015-218675, vol. II, Atmos_10): sphere with C_D = 0.1 fired from
# sea level at the equator northward along the prime meridian at 45 deg elevation, 1000 ft/s
# north and 1000 ft/s up (relative to the Earth), over the rotating WGS-84 ellipsoid with J2
# gravitation; zero body rate relative to the launch platform (the Earth). Checks the Coriolis
# terms of the translational equations (as simupy-flight's nesc_case10.py encodes the case).
name: nesc_case10_northward_cannonball
description: "NESC case 10: northward cannonball, WGS-84 rotating, J2"
vehicle: ../../vehicles/nesc/sphere.yaml
duration: 30 s
output_rate: 10
integrator: {method: rk4, step: 0.1}
environment: {atmosphere: isa, earth: wgs84}
geo_origin: {latitude: 0, longitude: 0, altitude: 0}
initial:
  position_g: [0, 0, 0]
  velocity_g: [1000 ft/s, 1000 ft/s, 0]
  attitude: {psi: 0 deg}     # nose north
  rates_b: [0, 0, 0]
  rates_relative_to: earth
