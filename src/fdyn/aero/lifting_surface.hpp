#pragma once
//! A rectangular lifting surface (wing, horizontal stabilizer, vertical fin) with optional
//! control surfaces (ailerons/flaperons, elevator, rudder), paper 000, eqs. 26-32.
//!
//! Model. The surface is cut into `strips` spanwise strips of equal width. Each strip sees
//! its own local flow: the CG velocity plus omega x r at the strip (so roll, pitch and yaw
//! rates give the damping moments of strip theory, cf. DATCOM 7.1.2.2 / 7.4), minus the air
//! velocity of any rotor wash tube covering it (paper Fig. 6), plus an angle shift from
//! downwash (horizontal tail) or sidewash (fin) set by the assembly.
//!
//! Finite-wing lift (eqs. 26-28): the strip's effective section angle is
//!   alpha_e = alpha_geo - alpha_i,   alpha_i = c_ya / (e pi lambda),
//! solved by a chord-Newton iteration whose step uses the attached-flow slope, so in the
//! linear range c_ya = (c_ya0 + c_ya0^a alpha) / (1 + 57.3 c_ya0^a / (e pi lambda)) exactly
//! (c_ya0^a per degree), and beyond the section's stall the section data (Airfoil interface)
//! set the lift: the finite wing stalls where its section does, at a larger geometric angle.
//! Drag (eqs. 29-31): c_xa = c_xap + c_xai with induced c_xai = c_ya^2 / (e pi lambda) and
//! profile c_xap = max(c_xa0 + k c_ya^2, section c_d(alpha_e)) (the section's own drag takes
//! over in stall and reverse flow). Wave drag is neglected (low speed, as in the paper).
//! Forces Y = c_ya S q, X = c_xa S q; pitching moment m = c_m S b_A q about the strip's
//! quarter chord (eq. 32).
//!
//! Surface frame: x_s along the chord (forward), y_s the surface normal ("up"), z_s along
//! the span. It is the body frame rotated about X by `dihedral` (0 = horizontal; -90 deg =
//! vertical fin, whose normal points to the LEFT (-Z) so that its angle of attack is +beta and
//! its span runs upward). Incidence pitches the chord nose-up about z_s.
//!
//! Control surfaces (GOST sign conventions): a positive deflection moves the trailing edge
//! toward -y_s (elevator: trailing edge down; rudder: trailing edge right; right aileron
//! down) and adds tau * delta to the strip's angle (tau from the flap-chord ratio, thin-airfoil
//! theory, see flap_effectiveness()). "Antisymmetric" surfaces (ailerons) deflect +delta on
//! the right half (z_s > 0) and -delta on the left. Positive deflections give negative
//! moments (m_z for elevator, m_x for ailerons, m_y for rudder), as GOST 20058 requires.
#include <algorithm>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "fdyn/aero/airfoil.hpp"
#include "fdyn/aero/loads.hpp"
#include "fdyn/aero/strip_kernel.hpp"
#include "fdyn/io/config.hpp"

namespace fdyn {

inline constexpr int kMaxSurfaceStrips = 32;
inline constexpr int kMaxControlsPerSurface = 3;
//! [rad] default grid step of the tabulated strip solution: 0.1 deg. The solution is exactly
//! linear in the geometric angle wherever the section data are (the attached range of the
//! tables, the linear model), so the interpolation error is confined to cells that contain a
//! table breakpoint or the post-stall blend; measured against the exact solve over -180..180 deg
//! for the NACA 2412/0012 tables: |dc| <= 2.7e-3 at the stall kinks (tests/unit/test_aero_surface.cpp).
inline constexpr double kDefaultStripTableStep = 0.1 * kPi / 180.0;

//! A strip's solution of the finite-wing equations at one geometric angle (after shifts and
//! deflections): section lift, profile drag, quarter-chord moment at the effective angle, and
//! the induced angle alpha_i.
struct StripSolution {
  double cl = 0.0, cd_section = 0.0, cm = 0.0;  //!< [-] section coefficients at alpha - alpha_i
  double alpha_i = 0.0;                           //!< [rad] induced angle
};

//! The strip solution vs geometric angle on a uniform grid over [-pi, pi] (the solution depends
//! on nothing else: no Mach or Reynolds dependence in the strip model), interpolated linearly.
//! Built once by LiftingSurfaceParams::finalize(); immutable afterwards.
struct StripSolutionTable {
  double step = 0.0;      //!< [rad] grid step; empty table when 0
  double inv_step = 0.0;  //!< [1/rad]
  std::vector<StripSolution> node;  //!< node k at alpha = -pi + k step
  bool empty() const { return node.empty(); }
  StripSolution operator()(double alpha) const;  //!< alpha in [-pi, pi]
};

//! Inline: called for every strip of every surface at every evaluation.
inline StripSolution StripSolutionTable::operator()(double alpha) const {
  const double x = (alpha + kPi) * inv_step;
  const int last = static_cast<int>(node.size()) - 2;
  const int k = std::clamp(static_cast<int>(x), 0, last);
  const double w = std::clamp(x - k, 0.0, 1.0);
  const StripSolution& a = node[static_cast<std::size_t>(k)];
  const StripSolution& b = node[static_cast<std::size_t>(k) + 1];
  return StripSolution{a.cl + w * (b.cl - a.cl), a.cd_section + w * (b.cd_section - a.cd_section),
                       a.cm + w * (b.cm - a.cm), a.alpha_i + w * (b.alpha_i - a.alpha_i)};
}


struct ControlSurfaceParams {
  std::string name;       //!< e.g. "aileron", the vehicle maps it to an input
  int channel = 0;        //!< index into the deflection array passed to loads()
  double eta_inner = 0;   //!< [-] spanwise start as a fraction of the (semi)span
  double eta_outer = 1;   //!< [-] spanwise end
  double chord_ratio = 0.25;  //!< [-] c_f / c
  double tau = 0.0;       //!< [-] d alpha / d delta (derived from chord_ratio unless given)
  bool antisymmetric = false;  //!< ailerons: +delta right, -delta left
  double max_deflection = 0.5;  //!< [rad] limit (for mixing and trim bounds)
};

struct LiftingSurfaceParams {
  std::string name;
  AirfoilPtr airfoil;        //!< section data (lift slope, zero-lift angle, stall)
  double area = 1.0;         //!< [m^2] S
  double span = 1.0;         //!< [m] b (whole span for symmetric surfaces, height of a fin)
  double chord = 1.0;        //!< [m] b_A = S / b (rectangular)
  double aspect_ratio = 1.0;  //!< [-] lambda used in eqs. 27, 30 (geometric or effective)
  double oswald = 0.85;      //!< [-] e
  double cxa0 = 0.0;         //!< [-] profile drag at zero lift (eq. 31)
  double k_profile = 0.0;    //!< [-] k of eq. 31
  double incidence = 0.0;    //!< [rad] rigging angle (chord nose-up vs body X)
  double dihedral = 0.0;     //!< [rad] roll of the surface frame about body X (fin: -90 deg)
  double q_ratio = 1.0;      //!< [-] dynamic-pressure ratio at the surface (tail efficiency)
  //! Optional flat-plate post-stall blend (for section models without full-range data, such
  //! as the paper's linear model): beyond |alpha_e - alpha0| = post_stall_start the section
  //! values fade (smoothstep over post_stall_width) into the flat plate of Hoerner
  //! (Fluid-Dynamic Drag, ch. 3): c_l = c_d90 sin a cos a, c_d = c_d90 sin^2 a. 0 = off.
  double cd90 = 0.0;
  double post_stall_start = 0.0;  //!< [rad]
  double post_stall_width = 0.0;  //!< [rad]
  bool symmetric = true;     //!< strips from -b/2..b/2 about `position_b`; else 0..b along z_s
  int strips = 8;
  Vec3 position_b = Vec3::Zero();  //!< [m] quarter chord at the centre (or root) of the surface
  std::vector<ControlSurfaceParams> controls;
  //! [rad] grid step of the tabulated strip solution (see StripSolution); 0 = solve the
  //! induced-angle equation at every strip and evaluation (exact, ~3-8 section lookups per strip).
  double strip_table_step = kDefaultStripTableStep;
  // Derived at construction (see finalize()):
  Mat3 axes_b = Mat3::Identity();  //!< columns x_s, y_s, z_s in body axes
  double lift_slope_2d = 2 * kPi;   //!< [1/rad] c_ya0^alpha of the section
  double alpha0 = 0.0;              //!< [rad] zero-lift angle of the section
  std::array<Vec3, kMaxSurfaceStrips> strip_pos_b{};  //!< [m] strip quarter-chord points
  std::array<double, kMaxSurfaceStrips> strip_eta{};  //!< [-] signed spanwise coordinate
  //! The strip points again as structure of arrays for the two-lane strip loop (padded to an even
  //! count by repeating the last strip), with each strip's side (+1 right / outer, -1 left) and the
  //! controls covering it (bit c set: control c acts on the strip).
  std::array<double, kMaxSurfaceStrips> strip_x{}, strip_y{}, strip_z{}, strip_side{};
  std::array<unsigned, kMaxSurfaceStrips> strip_controls{};
  StripSolutionTable strip_table;  //!< empty when strip_table_step == 0
  //! The strip points and control coverage for the SIMD strip kernel (aero/strip_kernel.hpp).
  aero_detail::StripArrays strip_arrays{};
  //! Instruction-set level of surface_loads() (the widest available; results are the same at every level).
  SimdLevel simd_level = SimdLevel::baseline;
  //! Fills the derived fields (frame, strip positions, strip table); throws InputError when
  //! inconsistent. Call again after changing any parameter.
  void finalize();
};

//! Loads a section data file (normally fdyn::load_airfoil, or a loader that reads each file once
//! for several surfaces; passed in so that this component does not depend on the airfoil-table code).
using AirfoilFileLoader = std::function<AirfoilPtr(const std::filesystem::path&)>;

//! Reads a surface: {area, span, aspect_ratio (optional), oswald, airfoil (a file name, read
//! with `loader`, or {model: linear, lift_slope, alpha0, stall_angle, cd0, k}), position,
//! incidence, dihedral, q_ratio, symmetric, strips, cxa0, k, post_stall, controls: [...]}.
//! `channels` names the control inputs a control surface may be tied to (its `input:`).
LiftingSurfaceParams read_lifting_surface(const ConfigNode& n, const std::vector<std::string>& channels,
                                          AirfoilFileLoader loader = nullptr);

//! Flap effectiveness tau = d alpha_0 / d delta of a plain trailing-edge flap with chord
//! ratio E = c_f/c from thin-airfoil theory (Glauert): tau = 1 - (theta_f - sin theta_f)/pi,
//! cos theta_f = 2E - 1 (Abbott & von Doenhoff sec. 8.3; DATCOM 6.1.1.1 before its empirical
//! correction, which the vehicle file may apply through `tau`).
double flap_effectiveness(double chord_ratio);

//! Finite-wing lift-curve slope of eq. 27 [1/rad] from the section slope a0 [1/rad]:
//! a0 / (1 + a0 / (e pi lambda)) (eq. 27 with c_ya0^a = a0 / 57.3 per degree).
double finite_wing_lift_slope(double a0_per_rad, double oswald, double aspect_ratio);

//! Inputs of one evaluation.
struct SurfaceFlow {
  double alpha_shift = 0.0;  //!< [rad] added to every strip's angle (downwash < 0, sidewash)
  const RotorWash* washes = nullptr;  //!< rotor slipstreams (may be null)
  int wash_count = 0;
  //! Control deflections by channel [rad] (positive: trailing edge toward -y_s).
  const double* deflections = nullptr;
  int deflection_count = 0;
};

struct SurfaceResult {
  AeroLoads loads;
  double lift_coefficient = 0.0;  //!< [-] area-weighted mean c_ya over the strips (own q)
  double max_alpha_eff = 0.0;     //!< [rad] largest |alpha_e - alpha0| over the strips
  double lift = 0.0;              //!< [N] total force along the surface normal y_s
  double wash_fraction = 0.0;     //!< [-] area fraction immersed in rotor wash
};

//! The exact strip solution at geometric angle alpha [rad] (iterated to 1e-12 rad); what the
//! table samples.
StripSolution solve_strip(const LiftingSurfaceParams& p, double alpha);

//! Evaluates the loads of a surface. Pure function, no allocation. With a strip table, the strips
//! run in the SIMD strip kernel (aero/strip_kernel.hpp: two or four strips per vector) with the
//! operations of the scalar form, so the result is bit-identical to surface_loads_scalar() (unit test).
SurfaceResult surface_loads(const LiftingSurfaceParams& p, const AirframeKinematics& k, const SurfaceFlow& f);
//! The same with the strip kernel of the given instruction-set level (tests, benchmarks).
SurfaceResult surface_loads(const LiftingSurfaceParams& p, const AirframeKinematics& k, const SurfaceFlow& f,
                            SimdLevel level);
//! Several surfaces in one strip-kernel call (out[s] = surface_loads(*p[s], k, *f[s]), the same
//! bits): the kernel computes every surface's strip flows first, then their solutions, so that the
//! dependency chains of small surfaces (tails, fins: one vector of strips each) overlap. Surfaces
//! the kernel does not take, or beyond the kernel's surface count, are evaluated one by one.
void surface_loads(const LiftingSurfaceParams* const* p, const SurfaceFlow* const* f, int count,
                   const AirframeKinematics& k, SurfaceResult* out);
//! The same, one strip at a time (reference form of surface_loads()).
SurfaceResult surface_loads_scalar(const LiftingSurfaceParams& p, const AirframeKinematics& k, const SurfaceFlow& f);

}  // namespace fdyn
