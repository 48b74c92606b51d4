# The tiltrotor of paper 000 (Myasnikov & Il'in, Aerospace MAI Journal 30(3), 2023, table
# "mass and geometric characteristics"). Values marked [paper] are the paper's; every other value
# says where it comes from. Scaling from the XV-15 uses the linear factor k = 0.75 (fuselage length
# 9.6 m vs 12.8 m; wing span 9.0 m vs 9.8 m -> 0.92) and the area factor 13.02/16.8 = 0.775 (wing
# areas); XV-15 data: Maisel, Giulianetti & Dugan, NASA SP-2000-4517 (2000) App. A; Ferguson,
# NASA CR-166536 (1988); Harendra et al., NASA TM-81244 (Bell/NASA XV-15 simulation model, 1973/80).
#
# Structural frame (all positions): GOST body axes X forward, Y up, Z right wing, origin at the
# centre of mass in AIRPLANE configuration (delta = 0). The CG moves when the nacelles tilt.
type: tiltrotor
name: paper000_tiltrotor
description: "Urban air-taxi tiltrotor of paper 000: 2085 kg, two 5 m rotors at the wing tips"

mass:
  mass: 2085 kg                          # [paper] m0
  # [paper] inertia about the CG in airplane configuration (delta = 0), tensor [[Ixx,-Ixy,0],[-Ixy,Iyy,0],[0,0,Izz]]
  inertia_airplane: {Ixx: 4678, Iyy: 5557, Izz: 1959, Ixy: 220}   # kg m^2
  # [paper] CG at 28 % of the wing MAC in airplane configuration. MAC = S/b = 1.447 m
  # (rectangular wing, [paper] "rectangular planform"), so the MAC leading edge is 0.405 m ahead
  # of the CG and the wing quarter chord 0.043 m ahead of it (see wing.position).
  cg_percent_mac: 28

nacelles:
  # Tilting part of each nacelle (engine/motor, gearbox, pylon, rotor hub and blades).
  # 170 kg each = 8.2 % of m0: XV-15 pylon+rotor group ~ 8-9 % of the 5900 kg design gross
  # weight per side (SP-2000-4517 App. A weight statement, 13000 lb GW), same fraction used here.
  mass: 170 kg
  # Pivot (conversion axis) at the wing tip, at 35 % chord (the wing spar; XV-15 conversion
  # spindle sits on the spar, SP-2000-4517 Fig. A-2), wing height 0.8 m above the CG.
  pivot: [-0.101, 0.80, 4.50]            # m, right nacelle; the left is mirrored (z -> -z)
  # CG of the tilting part from the pivot in HELICOPTER mode (delta = 90 deg), along the shaft:
  # 0.55 m (XV-15: about 40 % of the pivot-to-hub distance, engine/gearbox close to the spindle).
  cg_from_pivot: 0.55 m
  # Own inertia of the tilting part about its CG, axes: along the shaft / across (cylinder
  # 2.0 m long, radius 0.35 m, uniform: I_axial = m r^2/2, I_trans = m (3 r^2 + L^2)/12).
  inertia_axial: 10.4 kg m^2
  inertia_transverse: 62.0 kg m^2
  # Nacelle drag as an equivalent flat-plate area, at the pivot (Hoerner, Fluid-Dynamic Drag,
  # ch. 13: engine nacelles CD ~ 0.1 on frontal area 0.4 m^2).
  drag_area: 0.04 m^2
  # Tilt: [paper] delta from 90 deg (helicopter) to 0 deg (airplane) at 1 deg/s. The actuator is a
  # rate-limited first-order servo, d delta/dt = sat(K (delta_cmd - delta), rate); K = 1 1/s.
  range: [0 deg, 90 deg]                 # [paper]
  rate: 1 deg/s                          # [paper]
  servo_gain: 1.0                        # 1/s (chosen; XV-15 conversion actuator is rate limited)

rotors:
  # [paper] two rotors, D = 5 m, 3 blades, sigma = 0.1146, NACA 23012; blade geometry and airfoil in the rotor file.
  file: ../rotors/paper000_rotor.yaml
  # Hub 1.3 m from the pivot along the shaft: XV-15 1.71 m (5.6 ft, SP-2000-4517 Fig. A-2) x 0.75.
  hub_from_pivot: 1.3 m
  # Counter-rotating mirror images: the left rotor turns as in the rotor file (ccw seen from above
  # in helicopter mode), the right rotor the other way (chosen; the paper does not say which).
  right_sense: cw
  # Non-flapping spinning inertia per rotor (hub, spinner, gearbox output) for the direct
  # gyroscopic moment; the blades' gyroscopic effects come through their flapping (eq. 3).
  hub_polar_inertia: 6.0 kg m^2
  # Drive-train polar inertia not in the blades (both gearboxes, interconnect shaft, motor rotors
  # referred to rotor speed): 40 kg m^2 (chosen; ~ 35 % of the blades' 2 x 3 x 19 kg m^2).
  drive_inertia: 40 kg m^2
  # Fidelity (overrides the rotor file's model section): individual_blades | revolution_average
  load_form: individual_blades
  # Hub kinematics of the flap equation ([paper] eq. 3): full = the body's angular acceleration and
  # the hub's specific force (CG specific force + omega-dot x r + omega x (omega x r) + nacelle tilt
  # terms), the rotor/body acceleration coupling solved exactly; gravity_only = omega-dot 0 and
  # specific force -g (unaccelerated-flight simplification, for comparison).
  hub_acceleration: full
  # Rotor speed schedule vs nacelle angle (cross-shafted: one speed). Helicopter mode 80 rad/s
  # (rotor file); airplane mode 70 rad/s = 0.88 x, the XV-15 ratio 517/589 rpm (SP-2000-4517).
  speed_schedule: {x: [0, 30, 60, 90], y: [70, 70, 80, 80]}     # deg -> rad/s
  # Helicopter controls phase-out with nacelle angle: cyclic and differential controls fully
  # active at 90 deg, off at 0 deg ([paper]: in airplane mode the "helicopter" controls are off);
  # linear in between as in the XV-15 mixing (TM-81244 control-system description).
  helicopter_gain: {x: [0, 90], y: [0, 1]}                      # deg -> -
  # Wake of each rotor at the wing (paper Fig. 6): radius 0.9 R (contraction just below the disk;
  # Leishman, Principles of Helicopter Aerodynamics ch. 2/3: far-wake radius 0.707 R). Air velocity
  # in the tube = wash_velocity_factor * v_i (momentum theory: v_i at the disk, 2 v_i far below).
  # 1.0 (the disk value; the wing sits only 1.3 m below the hub and the flow stagnates on it) is
  # chosen conservatively. With the wing's 3-D normal drag 1.25 (below) the model gives a hover
  # download of 5 % of the thrust: only 3.3 m^2 of wing per side lies under each wake here, less
  # than on the XV-15, whose measured download is ~ 8-12 % ("8 % of lift" with flaperons down,
  # Flight International XV-15 flight test, 1998).
  wash_radius_factor: 0.9
  wash_velocity_factor: 1.0

controls:
  # Pilot/autopilot effector commands (rad inside; deg here). Ranges: XV-15 (TM-81244, SP-2000-4517)
  # Collective at 0.7 R: the XV-15 blade pitch runs from ~0 deg (hover) to ~ 47 deg (airplane mode,
  # 300 kt) at 0.75 R (SP-2000-4517); airplane-mode pitch ~ atan(V / (0.7 Omega R)) + a few deg.
  collective: [-5 deg, 55 deg]
  long_cyclic: [-10 deg, 10 deg]         # XV-15 +-10 deg longitudinal cyclic
  diff_collective: [-3 deg, 3 deg]       # XV-15 +-3 deg (roll in hover)
  diff_cyclic: [-7 deg, 7 deg]           # XV-15 differential cyclic (yaw in hover), ~ +-7 deg
  elevator: [-20 deg, 20 deg]
  aileron: [-20 deg, 20 deg]
  rudder: [-20 deg, 20 deg]

power:
  # Installed shaft power 2 x 400 kW: the XV-15 power loading 2 x 1156 kW (LTC1K-4K, 1550 shp)
  # / 5900 kg = 0.39 kW/kg, applied to 2085 kg (816 kW) and rounded. Cross-shafted: total limit.
  installed_per_rotor: 400 kW
  # Governor: PI on rotor speed with a first-order engine lag. Natural frequency 3 rad/s, damping
  # 0.7 for the drive-train + blade polar inertia (~155 kg m^2): Ki = wn^2 I, Kp = 2 zeta wn I.
  governor: {kp: 650, ki: 1400, engine_lag: 0.2 s}    # N m s/rad, N m/rad, s

wing:
  # [paper] S = 13.02 m^2, b = 9.00 m, lambda = 6 (b^2/S = 6.22: the paper's lambda = 6 is used in
  # eqs. 27, 30), NACA 2412, rectangular.
  area: 13.02 m^2
  span: 9.0 m
  aspect_ratio: 6
  # Oswald factor 0.85 (Raymer eq. 12.50 for A = 6 straight wing gives 0.82; Glauert lifting line
  # gives 1/(1+tau) = 0.855 for the lift slope; tests/physics/test_wing_lifting_line.cpp).
  oswald: 0.85
  airfoil: ../airfoils/naca2412.yaml
  # Quarter chord of the MAC, 0.043 m ahead of the CG (28 % MAC, [paper]); high wing 0.8 m above it.
  position: [0.043, 0.80, 0.0]
  incidence: 3 deg                       # XV-15 wing incidence 3 deg (SP-2000-4517 App. A)
  # Profile drag eq. 31: cxa0 = 0.0095 (NACA 2412 cd_min 0.006 plus roughness/interference,
  # Raymer table 12.x form factor ~1.4), k = 0.006 (section polar curvature).
  cxa0: 0.0095
  k: 0.006
  strips: 12
  # Wing normal to the flow (hover download): the 2-D table's c_d(90) = 2.0 is replaced by the 3-D
  # value of a flat plate of aspect ratio 6, c_d90 = 1.25 (Hoerner, Fluid-Dynamic Drag, 3-16),
  # faded in between 30 and 55 deg (beyond the 2412's stall at ~16 deg + the induced angle).
  post_stall: {cd90: 1.25, start: 30 deg, width: 25 deg}
  controls:
    # Flaperons on the outer 45 % of the semispan, 25 % chord (XV-15 flaperons: ~ 0.25 c, outboard).
    - {input: aileron, eta_inner: 0.55, eta_outer: 1.0, chord_ratio: 0.25, antisymmetric: true, max_deflection: 20 deg}

horizontal_tail:
  # 3.6 m^2 = XV-15 50.25 ft^2 (4.67 m^2) x 0.775; span 3.45 m (XV-15 aspect ratio 3.3 kept).
  area: 3.6 m^2
  span: 3.45 m
  oswald: 0.8
  airfoil: ../airfoils/naca0012.yaml    # [paper]
  # Tail arm 4.9 m from the wing quarter chord (XV-15 6.5 m x 0.75), 0.5 m above the CG.
  position: [-4.86, 0.50, 0.0]
  incidence: 0 deg
  q_ratio: 0.9                           # tail dynamic-pressure ratio (DATCOM 4.4.1 / Roskam: 0.85-0.95)
  cxa0: 0.010
  k: 0.0
  strips: 4
  controls:
    - {input: elevator, eta_inner: 0.0, eta_outer: 1.0, chord_ratio: 0.30, max_deflection: 20 deg}

vertical_tails:
  # Twin end-plate fins at the tips of the stabilizer, as on the XV-15 (2 x 25.3 ft^2 x 0.775 -> 1.8 m^2
  # each), height 1.55 m, NACA 0012 [paper]. Effective aspect ratio 1.55 x geometric for the
  # end-plate effect of the stabilizer (DATCOM 5.3.1.1, Fig. 5.3.1.1-22-type factor for a fin on a
  # horizontal surface tip).
  - area: 1.8 m^2
    span: 1.55 m
    aspect_ratio: 2.07
    oswald: 0.8
    airfoil: ../airfoils/naca0012.yaml
    position: [-4.95, 0.35, 1.725]       # root quarter chord at the right stabilizer tip
    dihedral: -90 deg
    symmetric: false
    cxa0: 0.010
    strips: 3
    controls:
      - {input: rudder, eta_inner: 0.0, eta_outer: 1.0, chord_ratio: 0.30, max_deflection: 20 deg}
  - area: 1.8 m^2
    span: 1.55 m
    aspect_ratio: 2.07
    oswald: 0.8
    airfoil: ../airfoils/naca0012.yaml
    position: [-4.95, 0.35, -1.725]
    dihedral: -90 deg
    symmetric: false
    cxa0: 0.010
    strips: 3
    controls:
      - {input: rudder, eta_inner: 0.0, eta_outer: 1.0, chord_ratio: 0.30, max_deflection: 20 deg}

fuselage:
  length: 9.6 m                          # [paper] l_f
  # Cabin width 1.5 m / height 1.7 m: 5-seat air taxi; XV-15 fuselage ~1.6 m wide x 0.75 scale is
  # too narrow for 4 passengers; values of the AW609 class scaled by 0.9 (AW609 cabin 1.42 x 1.42 m).
  width: 1.5 m
  height: 1.7 m
  nose_length: 2.0 m                     # elliptic nose, l_n / d = 1.25
  tail_length: 4.6 m                     # tail cone to the stabilizer
  tail_width_ratio: 0.2
  nose: [3.60, 0.0, 0.0]                 # nose 3.6 m ahead of the CG (37.5 % of l_f, XV-15-like layout)
  cx0: 0.09                              # on the frontal area 2.0 m^2 (Hoerner ch. 13: cabin fuselages 0.08-0.12)
  cdc: 1.2                               # circular-cylinder crossflow drag, subcritical (Allen & Perkins, NACA TR-1048)
  eta_cf: 0.68                           # crossflow drag proportionality for l/d ~ 6 (NACA TR-1048, Fig. 4)
  stations: 24

interference:
  # DATCOM 4.4.1 downwash at the stabilizer: tail 0.3 m below the wing root chord plane,
  # arm 4.9 m; DATCOM 5.6.1.1 sidewash with the wing 0.8 m above the body axis (z_w = -0.8 m,
  # DATCOM's z down positive), body depth 1.7 m.
  tail_height: -0.30 m
  wing_height_below_body_axis: -0.80 m
