# The tumbling brick of NESC check case 2 (NASA/TM-2015-218675, vol. II, Atmos_02): case 3's
# brick (8 x 4 x 2.25 in, mass and inertia as nesc_case02.py gives them) with no aerodynamics
# at all (no drag, no damping), so only gravitation and the rotational equations act.
type: rigid_body
name: nesc_brick_no_aero
description: "NESC check-case brick without aerodynamics"
mass_properties:
  mass: 0.155404754 slug
  inertia: {Ixx: 0.001894220 slug ft^2, Iyy: 0.007194665 slug ft^2, Izz: 0.006211019 slug ft^2}
  # GOST body axes: Iyy (yaw, about the up axis) is the NED Izz, Izz (pitch) the NED Iyy.
aerodynamics: none
