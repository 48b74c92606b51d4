# NESC check case 7 (NASA/TM-2015-218675, vol. II, Atmos_07): case 6 in a steady wind of
# 20 ft/s from due west (the air moves east).
name: nesc_case07_sphere_steady_wind
description: "NESC case 7: sphere with drag in a steady 20 ft/s west wind, WGS-84 rotating, J2"
vehicle: ../../vehicles/nesc/sphere.yaml
duration: 30 s
output_rate: 10
integrator: {method: rk4, step: 0.1}
environment:
  atmosphere: isa
  earth: wgs84
  wind_g: [0, 0, 20 ft/s]   # local normal axes (north, up, east): towards the east
geo_origin: {latitude: 0, longitude: 0, altitude: 0}
initial:
  position_g: [0, 30000 ft, 0]
  velocity_g: [0, 0, 0]
