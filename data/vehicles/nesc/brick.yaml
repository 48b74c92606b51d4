# The tumbling brick of NESC check case 3 (NASA/TM-2015-218675, vol. II, Atmos_03): a standard
# US face brick, 8 x 4 x 2.25 in. Mass and inertia as nesc_case03.py gives them (and
# data/nesc/models/brick_inertia.dml); aerodynamics from the check case's DAVE-ML model
# (rate damping Clp = Cmq = Cnr = -1 per radian, reference area 0.22222 ft^2, span 0.33333 ft,
# chord 0.66667 ft from the file), with its drag coefficient held at 0 as the case prescribes.
type: rigid_body
name: nesc_brick
description: "NESC check-case brick with DAVE-ML aerodynamic damping, no drag"
mass_properties:
  mass: 0.155404754 slug
  inertia: {Ixx: 0.001894220 slug ft^2, Iyy: 0.007194665 slug ft^2, Izz: 0.006211019 slug ft^2}
  # GOST body axes: Iyy (yaw, about the up axis) is the NED Izz, Izz (pitch) the NED Iyy.
aerodynamics:
  daveml: ../../nesc/models/brick_aero.dml
  set: {CD: 0}
