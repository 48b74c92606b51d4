# The sphere of NASA's NESC six-degree-of-freedom check cases 2-10 (NASA/TM-2015-218675,
# vol. II, "Atmos" cases; as encoded by simupy-flight's nesc_case04.py and following):
# 1 slug, Ixx = Iyy = Izz = 3.6 slug ft^2, reference area 0.1963495 ft^2 (0.5 ft diameter),
# constant drag coefficient C_D = 0.1, no lift, no moments.
type: rigid_body
name: nesc_sphere
description: "NESC check-case sphere, constant C_D = 0.1"
mass_properties:
  mass: 1 slug
  inertia: {Ixx: 3.6 slug ft^2, Iyy: 3.6 slug ft^2, Izz: 3.6 slug ft^2}
reference:
  area: 0.1963495 ft^2
  span: 1 ft       # NESC reference lengths b = c = 1 ft (no moments use them here)
  chord: 1 ft
aerodynamics:
  axes: wind
  c_xa: 0.1
