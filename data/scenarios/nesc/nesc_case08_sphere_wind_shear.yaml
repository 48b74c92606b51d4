# NESC check case 8 (NASA/TM-2015-218675, vol. II, Atmos_08): case 6's sphere dropped from
# 30 000 ft at the equator over the rotating WGS-84 ellipsoid, in a wind towards the east that
# varies linearly with altitude (70 ft/s at 30 000 ft, -20 ft/s at sea level), read from a
# data file (env/environment.hpp, wind_profile).
name: nesc_case08_sphere_wind_shear
description: "NESC case 8: sphere with drag in a linear wind shear (east wind 70 ft/s at 30 000 ft to -20 ft/s at 0 ft), WGS-84 rotating, J2"
vehicle: ../../vehicles/nesc/sphere.yaml
duration: 30 s
output_rate: 10
integrator: {method: rk4, step: 0.1}
environment:
  atmosphere: isa
  earth: wgs84
  wind_profile:
    east: {csv: ../../nesc/winds/case08_wind_shear.csv, x_column: height_m, y_column: east_m_s}
geo_origin: {latitude: 0, longitude: 0, altitude: 0}
initial:
  position_g: [0, 30000 ft, 0]
  velocity_g: [0, 0, 0]
