# NESC check case 6 (NASA/TM-2015-218675, vol. II, Atmos_06): sphere with C_D = 0.1 dropped
# from 30 000 ft over the rotating WGS-84 ellipsoid with J2 gravitation, still air.
name: nesc_case06_sphere_ellipsoid
description: "NESC case 6: sphere with drag, WGS-84 rotating, J2"
vehicle: ../../vehicles/nesc/sphere.yaml
duration: 30 s
output_rate: 10
integrator: {method: rk4, step: 0.1}
environment: {atmosphere: isa, earth: wgs84}
geo_origin: {latitude: 0, longitude: 0, altitude: 0}
initial:
  position_g: [0, 30000 ft, 0]
  velocity_g: [0, 0, 0]
