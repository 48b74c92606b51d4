# The F-16 of NESC check case 11 (NASA/TM-2015-218675, vol. II, Atmos_11), from NASA's F-16
# DAVE-ML package (data/nesc/models/F16_package, its README.html; B. Jackson, NASA, 2013):
#  - aerodynamics: F16_aero.dml (subsonic, Garza & Morelli NASA/TM-2003-212145 from the
#    NASA TP-1538 wind-tunnel data), coefficients about the moment reference centre;
#  - propulsion: F16_prop.dml (Stevens & Lewis thrust tables in power lever angle, altitude,
#    Mach), steady-state thrust along body X through the CG;
#  - mass properties: F16_inertia.dml with the CG at 25 % MAC, as the package README
#    prescribes for these tests (CG 1.132 ft ahead of the reference centre at 35 % MAC).
# Mass: 637.26 slug, the value the check-case report gives (and simupy-flight's F16_model.py
# uses); the DAVE-ML file's totalMass is 637.1595 slug (0.016 % less).
# Controls: the case flies with stability augmentation and autopilot off, so F16_control.dml
# passes the trimmed pilot controls straight to the surfaces and the engine:
# elevator = -25 deg x longitudinal stick, PWR = 100 x throttle. The fdyn inputs are the
# surfaces themselves (delta_e = elevator, trailing edge down positive, as the DAVE-ML file) and
# the throttle 0..1 (PWR / 100); ranges as F16_control.dml limits them.
type: rigid_body
name: nesc_f16
description: "F-16 from NASA's DAVE-ML package (aero, propulsion, inertia), CG 25 % MAC"
mass_properties:
  daveml: ../../nesc/models/F16_package/F16_inertia.dml
  set: {CG_PCT_MAC: 25}
  mass: 637.26 slug
aerodynamics: {daveml: ../../nesc/models/F16_package/F16_aero.dml}
propulsion: {daveml: ../../nesc/models/F16_package/F16_prop.dml}
controls: {throttle: [0, 1], delta_e: [-25 deg, 25 deg], delta_a: [-21.5 deg, 21.5 deg], delta_r: [-30 deg, 30 deg]}
# alpha: the aerodynamic tables' range (-10..45 deg).
limits: {alpha: [-10 deg, 45 deg], max_speed: 400}
