# NESC check case 1 (NASA/TM-2015-218675, vol. II, Atmos_01): dragless sphere dropped from
# 30 000 ft at the equator and the prime meridian over the rotating WGS-84 ellipsoid with J2
# gravitation. Checks gravitation and the translational equations. Initial rates are zero
# relative to inertial space (so the sphere turns relative to the Earth). Reference
# trajectories: ../shared/data/nesc/reference/Atmos_01_DroppedSphere (docs/nesc.md).
name: nesc_case01_dropped_sphere
description: "NESC case 1: dragless sphere, WGS-84 rotating Earth, J2"
vehicle: ../../vehicles/nesc/sphere_dragless.yaml
duration: 30 s
output_rate: 10
integrator: {method: rk4, step: 0.1}
environment: {atmosphere: isa, earth: wgs84}
geo_origin: {latitude: 0, longitude: 0, altitude: 0}
initial:
  position_g: [0, 30000 ft, 0]
  velocity_g: [0, 0, 0]
  rates_b: [0, 0, 0]
