# NESC check case 11 (NASA/TM-2015-218675, vol. II, Atmos_11): the unaugmented F-16 (NASA's
# DAVE-ML package) trimmed for straight and level flight 10 013 ft above the WGS-84 ellipsoid
# near the KFFA airport (36.01916667 N, 75.67444444 W) on a 45 deg true course (north-east)
# at 335.15 KTAS (V_north = V_east = 400 ft/s), then flown with the controls fixed at their
# trim values. Checks the trim solution and the air data over a rotating ellipsoidal Earth.
# The generic trim (analysis/trim_spec.hpp) solves angle of attack, pitch, roll, throttle and
# the three surfaces for steady flight relative to the local north/up/east axes (Coriolis,
# centripetal and transport-rate terms included; body rates = Earth rate + transport rate, as
# the NASA simulations start with zero body rates relative to the local axes).
name: nesc_case11_f16_trimmed_flight
description: "NESC case 11: F-16 trimmed level flight at 10 013 ft, 335.15 KTAS, WGS-84 rotating, J2"
vehicle: ../../vehicles/nesc/f16.yaml
duration: 200 s
output_rate: 10
integrator: {method: rk4, step: 0.02}
environment: {atmosphere: isa, earth: wgs84}
geo_origin: {latitude: 36.01916667, longitude: -75.67444444, altitude: 0}
initial:
  # speed: |(400, 400)| ft/s = 565.685 ft/s; heading: GOST yaw (positive nose left), -45 deg = north-east.
  # lateral: fixed: wings level, aileron and rudder 0, as the case trims (pitch, throttle, stick).
  trim: {speed: 565.685425 ft/s, height: 10013 ft, heading: -45 deg, lateral: fixed}
