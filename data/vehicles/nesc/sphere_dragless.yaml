# The dragless sphere of NESC check case 1 (NASA/TM-2015-218675, vol. II): the check-case
# sphere (1 slug, 3.6 slug ft^2) with its drag coefficient set to zero, so only gravitation acts.
type: rigid_body
name: nesc_sphere_dragless
description: "NESC check-case sphere without drag"
mass_properties:
  mass: 1 slug
  inertia: {Ixx: 3.6 slug ft^2, Iyy: 3.6 slug ft^2, Izz: 3.6 slug ft^2}
aerodynamics: none
