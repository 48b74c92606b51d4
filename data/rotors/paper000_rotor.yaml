# Proprotor of the paper-000 tiltrotor (Myasnikov & Il'in 2023, table "mass and geometry"):
# D = 5 m, 3 blades, solidity 0.1146, NACA 23012 blades, XV-15 twist (see `twist` for the source used).
# Values the paper does not give are chosen here; each says where it came from.
name: paper000_rotor
description: "Paper 000 tiltrotor proprotor, left rotor (counter-clockwise from above in helicopter mode)"
blades: 3                      # paper table
radius: 2.5 m                  # paper table: D = 5 m
# Spinner/hub radius 15 % R: XV-15 blade root cutout is ~0.09-0.15 R (Maisel et al., NASA SP-2000-4517,
# blade and spinner drawings); 15 % chosen for a small rotor with a proportionally larger hub.
root_cutout: 0.375 m
# Flap hinge offset 4 % R: typical articulated-rotor value 3-5 % R (Leishman, Principles of Helicopter
# Aerodynamics, 2nd ed., Ch. 4). gives nu_beta^2 = 1 + 1.5 e/(1-e) = 1.0625. (The XV-15 hub is a gimbal,
# e = 0; the paper's eq. 3 is written for an offset hinge, so a small offset is kept.)
hinge_offset: 0.1 m
# Constant chord derived from the paper's solidity: c = sigma pi R / N = 0.300 m.
chord: {solidity: 0.1146}
# Geometric twist vs r/R: the XV-15 blade twist. The paper uses the XV-15 twist (its Fig. 5, from
# Ferguson, NASA CR-166536, 1988); that report's table could not be found in the references available
# here (searched: CR-166536, TM-81244, TM-86833, SP-2000-4517, TP-2004-212262, JSBSim/FlightGear data,
# CFD papers). The numbers below are the public XV-15 blade-element model of Flexcompute's Flow360
# (github.com/flexcompute/Flow360, tests/simulation/translator/utils/xv15_bet_disk_helper.py,
# `radial_loc_for_twist` / `radial_twists_pitch_0`, R = 150 in, pitch 0 at 0.75 R), whose blade
# geometry is that of Jia, Moore & Wang 2022 (arXiv:2201.11560), validated there against the XV-15
# hover and airplane-mode test data. Stations 13.5, 25.5, 37.36, 76.5, 120, 150 in -> r/R below;
# twist values rounded to 0.01 deg. 36.3 deg from 0.09 R to the tip (the commonly quoted XV-15 total
# is ~41 deg from the rotor centre). Linear between the stations; only differences matter (the
# collective is referred to 0.7 R, eq. 9).
twist:
  x: [0.09,  0.17,  0.2490, 0.51, 0.80,  1.00]
  y: [30.30, 26.05, 21.01,  6.60, -1.51, -6.02]   # deg
# Blade mass per length 3.8 kg/m (uniform): blade mass outboard of the hinge 9.1 kg, chosen for a Lock
# number gamma = rho a c R^4 / I_beta ~ 5 (XV-15: ~3.8, helicopter rotors 5-10; Johnson, Rotorcraft
# Aeromechanics, Ch. 5); comparable to composite blades of this size.
mass_per_length: 3.8 kg/m
# Pitch-flap coupling delta3 = 15 deg (k = tan delta3 = 0.27, flap up -> pitch down): XV-15 gimbal
# (Ferguson CR-166536; quoted there as -15 deg in Bell's sign convention).
delta3: 15 deg
precone: 0 deg
flap_spring: 0                 # N m/rad, pure hinge
sense: ccw                     # left rotor; the right rotor of the tiltrotor uses the opposite sense
# Rotor speed 80 rad/s (764 rpm): tip speed 200 m/s, tip Mach 0.59 at sea level - a little below the
# XV-15's 235 m/s hover tip speed (SP-2000-4517) for a quieter urban rotor; design CT/sigma ~ 0.10 at
# 2085 kg shared by two rotors.
rotor_speed: 80 rad/s
airfoil: ../airfoils/naca23012.yaml
# Induced-velocity factor beyond Prandtl's tip loss (swirl, wake contraction, non-uniform inflow;
# the paper gives none). Calibrated to the XV-15 full-scale hover test (Felker, Betzina & Signor,
# "Performance and loads data from a hover test of a full-scale XV-15 rotor", NASA TM-86833, 1985:
# figure of merit ~0.75-0.80 at CT/sigma ~ 0.10, the band quoted for that test; its tabulated
# points could not be retrieved here). With the `paper` inflow, Prandtl's tip loss (1/B ~ 1.05-1.07)
# and the NACA 23012 table's profile drag (kept as published, A&vD), 1.08 gives FM 0.78 at
# CT/sigma 0.10, 0.74 at 0.07 and 0.80 at 0.13-0.15 (`fdyn rotor`, revolution average; test
# PaperInflow.ShippedRotorFigureOfMeritInsideTheXv15Band), and a hover trim power of the aircraft of
# 1.41 x the ideal momentum power (PaperInflow.HoverTrimPowerOfAnXv15ClassRotor). 1.10 would give
# FM 0.77 but 1.44 x ideal (the wing download grows with the induced velocity): 1.08 keeps both
# inside their bands. (1.08 x 1/B ~ 1.08 x 1.05 = 1.13 in total: Leishman's typical hover kappa 1.15.)
induced_factor: 1.08
model:
  # paper: the paper's choice - Glauert mean inflow, Drees gradients above mu ~ 0.15, Prandtl tip
  # loss in axial flight, blended over mu 0.10-0.20 (no jump). Others: uniform | drees | bemt | pitt_peters
  inflow: paper
  load_form: individual_blades # individual_blades | revolution_average
  n_radial: 10                 # Gauss-Legendre points per blade
  n_azimuth: 24                # azimuth stations of the revolution average
  tip_loss: true
  small_angle: false
  radial_drag: true
