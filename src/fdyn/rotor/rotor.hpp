#pragma once
//! Blade-element rotor (paper 000, eqs. 3, 6-25): an immutable `RotorModel` (geometry, blade mass
//! integrals, airfoil, options) and an explicit `RotorState` (flapping + inflow states) kept
//! outside it. `RotorModel::evaluate()` returns the state derivatives and the hub loads for given
//! hub kinematics and controls. It does not allocate and keeps no mutable state, so one model can
//! be shared by many threads and by both rotors of a tiltrotor.
//!
//! ## Shaft axes (subscript _s) - GOST-like, helicopter-mode rotor
//!   origin at the hub centre; Y_s along the shaft, positive in the direction of positive thrust
//!   ("up" for a helicopter rotor); X_s "forward" (the nose direction when the shaft is mounted
//!   upright); Z_s = X_s x Y_s (to the right). For an upright rotor with no tilt the shaft axes are
//!   parallel to the body axes.
//! ## Azimuth and sense of rotation
//!   psi of a blade is measured from -X_s (downstream in forward flight, "the tail") in the
//!   direction of rotation. sense = +1: rotation vector along +Y_s (counter-clockwise seen from
//!   the +Y_s side, i.e. from above; advancing side on +Z_s = right); sense = -1: clockwise
//!   (advancing side on the left, as on Mil helicopters). Blade direction in the disk plane:
//!   e_r(psi) = (-cos psi, 0, sense * sin psi), direction of motion e_t(psi) = (sin psi, 0, sense * cos psi).
//! ## Flapping and controls (eqs. 9, 25)
//!   beta > 0 is flap up (towards +Y_s). Blade pitch
//!   theta(r, psi) = collective + twist(r) - twist(0.7 R) + cyclic_cos cos psi + cyclic_sin sin psi - tan(delta3) beta,
//!   i.e. the collective is the pitch at r = 0.7 R (paper: phi_7). The paper's first-harmonic
//!   flapping is beta = a0 - a1 cos psi - b1 sin psi (a1 > 0: disk tilted back towards psi = 0,
//!   b1 > 0: tilted towards psi = 270 deg).
//! ## Inflow ratio
//!   lambda = (hub velocity along +Y_s relative to the air + induced velocity down the shaft)/(Omega R),
//!   positive for flow down through the disk (the paper's lambda = mu tan(alpha) + lambda_i0 with
//!   alpha > 0 for a disk tilted forward into the flow).
//! ## Loads
//!   `RotorLoads::force_s`, `moment_s` are what the rotor applies to the hub/shaft, about the hub
//!   centre, in shaft axes: blade aerodynamic forces (on the flapped blade, so the thrust tilts
//!   with the tip-path plane), plus the blade flap inertial shear; moments through the offset flap
//!   hinges (zero for a central hinge) and the aerodynamic torque. The blade mass itself (its
//!   weight and its share of the vehicle acceleration) belongs to the vehicle's rigid body.
#include <array>
#include <filesystem>
#include <string>

#include "fdyn/aero/airfoil.hpp"
#include "fdyn/io/config.hpp"
#include "fdyn/math/table.hpp"
#include "fdyn/math/types.hpp"
#include "fdyn/rotor/blade_kernel.hpp"
#include "fdyn/rotor/section_lookup.hpp"

namespace fdyn {

inline constexpr int kRotorMaxBlades = 8;       //!< fixed-size state arrays (no allocation)
inline constexpr int kRotorMaxElements = 64;    //!< radial quadrature points per blade
inline constexpr int kRotorInflowStates = 3;    //!< Pitt-Peters: lambda_0, lambda_1s, lambda_1c

enum class InflowModel {
  uniform,      //!< Glauert uniform inflow (eqs. 10-12)
  drees,        //!< Glauert mean + Drees longitudinal/lateral gradients (eqs. 14-15)
  bemt,         //!< radial blade-element-momentum inflow, with optional Prandtl tip loss (eqs. 16-18)
  pitt_peters,  //!< Pitt-Peters 3-state dynamic inflow (beyond the paper)
  //! The paper's choice: Glauert mean inflow (eqs. 10-12) with the Drees gradients (eqs. 14-15)
  //! faded in above mu ~ 0.15 and Prandtl's tip loss (eq. 16, as its effective induced factor 1/B,
  //! B = 1 - sqrt(2 CT)/N) in axial flight faded out; blended continuously (paper_inflow_blend).
  paper,
};
enum class LoadForm {
  individual_blades,   //!< each blade at its own azimuth, loads summed instantaneously (reference)
  revolution_average,  //!< the paper's average over one revolution (eqs. 19-24), harmonic flapping
};

const char* to_string(InflowModel m);
const char* to_string(LoadForm f);
InflowModel inflow_model_from_string(const std::string& s);  //!< throws std::invalid_argument
LoadForm load_form_from_string(const std::string& s);        //!< throws std::invalid_argument

//! Numerical / modelling options (from the rotor file's `model:` section; can be overridden).
struct RotorOptions {
  InflowModel inflow = InflowModel::uniform;
  LoadForm load_form = LoadForm::individual_blades;
  int n_radial = 10;     //!< Gauss-Legendre points per blade, 2..kRotorMaxElements
  int n_azimuth = 24;    //!< azimuth stations of the revolution average, 4..360
  bool tip_loss = true;  //!< Prandtl tip loss (eq. 16), used with the BEMT inflow
  //! Linearized blade-element aerodynamics of eq. 6 (lift from U_T^2, alpha = theta - U_P/U_T,
  //! dT = dL, dQ = phi dL + dD): the classical closed-form theory. false: exact inflow angle.
  bool small_angle = false;
  bool radial_drag = true;  //!< yawed-flow radial drag dX_r of eq. 8
};

//! Immutable rotor parameters. All SI; angles in radians.
struct RotorParams {
  std::string name;
  int n_blades = 3;
  double radius = 0.0;         //!< [m] R
  double root_cutout = 0.0;    //!< [m] r_0, start of the aerodynamic blade
  double hinge_offset = 0.0;   //!< [m] l_r (e); 0 = central hinge / gimbal-like
  Table1D chord;               //!< [m] chord vs r/R
  Table1D twist;               //!< [rad] geometric twist vs r/R (any reference; collective is at 0.7 R)
  Table1D mass_per_length;     //!< [kg/m] blade mass per length vs r/R (from the hinge to the tip)
  double delta3 = 0.0;         //!< [rad] pitch-flap coupling angle, k = tan(delta3)
  double precone = 0.0;        //!< [rad] reference angle of the flap spring
  double flap_spring = 0.0;    //!< [N m/rad] hinge spring (0 = pure hinge)
  int sense = 1;               //!< +1 / -1, see the header comment
  double omega_nominal = 0.0;  //!< [rad/s] rotor speed
  AirfoilPtr airfoil;
  std::string airfoil_file;
  RotorOptions options;
  //! Rotor-rotor interference / non-ideal induced power factor applied to the induced velocity
  //! of the uniform/Drees/Pitt-Peters models (1 = ideal momentum theory). Paper: "only an
  //! induced-power correction" for the rotor-rotor interference.
  double induced_factor = 1.0;
};

//! Blade mass integrals of eq. 3 (about the flap hinge), computed from the mass per length.
struct BladeInertia {
  double mass = 0.0;       //!< [kg] blade mass outboard of the hinge
  double i_beta = 0.0;     //!< [kg m^2] I_beta = int m (r - e)^2 dr
  double i_beta_a = 0.0;   //!< [kg m^2] I_beta_a = int m r (r - e) dr  (shaft-motion terms)
  double s_beta = 0.0;     //!< [kg m]   S_beta = int m (r - e) dr  (hub acceleration, gravity: S_r)
  double nu2 = 1.0;        //!< flap frequency squared at the nominal speed, [per rev]^2
  double lock_number = 0.0;  //!< gamma = rho0 a c R^4 / I_beta at sea level, 0.75 R chord
};

//! Rotor state (explicit, outside the model). Interpretation by load form:
//!  - individual_blades: beta[k], beta_dot[k] of blade k = 0..n_blades-1 (blade k at psi + 2 pi k / N);
//!  - revolution_average: beta = [beta_0, beta_1c, beta_1s] (beta = b0 + b1c cos psi + b1s sin psi,
//!    i.e. a0 = b0, a1 = -b1c, b1 = -b1s) and beta_dot their time derivatives.
//! inflow: uniform/Drees: [lambda_0 (induced, mean), -, -]; Pitt-Peters: [lambda_0, lambda_1s, lambda_1c];
//! BEMT: unused (quasi-steady, computed per element).
struct RotorState {
  std::array<double, kRotorMaxBlades> beta{};      //!< [rad]
  std::array<double, kRotorMaxBlades> beta_dot{};  //!< [rad/s]
  std::array<double, kRotorInflowStates> inflow{};  //!< [-] induced inflow ratios
};

//! Hub kinematics and operating condition for one evaluation. All in shaft axes.
struct RotorInput {
  Vec3 v_air_s = Vec3::Zero();       //!< [m/s] hub velocity relative to the air (incl. wind)
  Vec3 omega_s = Vec3::Zero();       //!< [rad/s] angular velocity of the (non-rotating) shaft frame
  Vec3 omega_dot_s = Vec3::Zero();   //!< [rad/s^2] its derivative
  //! [m/s^2] hub acceleration minus gravity (specific force); at rest, shaft up: (0, +g, 0).
  Vec3 specific_force_s = Vec3::Zero();
  double azimuth = 0.0;      //!< [rad] psi of blade 0 (individual blades); integrate d psi/dt = Omega
  double omega = 0.0;        //!< [rad/s] rotor speed Omega > 0
  double collective = 0.0;   //!< [rad] pitch at 0.7 R (phi_7)
  double cyclic_cos = 0.0;   //!< [rad] phi_1c
  double cyclic_sin = 0.0;   //!< [rad] phi_1s
  double density = 1.225;    //!< [kg/m^3]
  double speed_of_sound = 340.294;  //!< [m/s] for Mach-dependent airfoil tables
};

//! Hub loads and diagnostics of one evaluation.
struct RotorLoads {
  Vec3 force_s = Vec3::Zero();   //!< [N] rotor on hub, shaft axes (thrust = force_s.y())
  Vec3 moment_s = Vec3::Zero();  //!< [N m] rotor on hub about the hub centre, shaft axes
  double thrust = 0.0;           //!< [N] along +Y_s
  double torque = 0.0;           //!< [N m] aerodynamic torque opposing rotation (shaft must supply it)
  double power = 0.0;            //!< [W] torque * Omega
  double h_force = 0.0;          //!< [N] eq. 20, along -X_s (rearwards) positive
  double side_force = 0.0;       //!< [N] eq. 21, along the advancing-side direction (sense * Z_s) positive
  double roll_moment = 0.0;      //!< [N m] eq. 24 form: int r dT sin psi (advancing-side lift)
  double pitch_moment = 0.0;     //!< [N m] eq. 23 form: int r dT cos psi
  double ct = 0.0, cq = 0.0;     //!< T/(rho A (Omega R)^2), Q/(rho A (Omega R)^2 R) (= CP)
  double mu = 0.0;               //!< in-plane advance ratio
  double lambda_c = 0.0;         //!< (hub velocity along +Y_s)/(Omega R) = mu tan(alpha)
  double lambda_i = 0.0;         //!< mean induced inflow ratio used in this evaluation
  double lambda = 0.0;           //!< lambda_c + lambda_i
  double a0 = 0.0, a1 = 0.0, b1 = 0.0;  //!< [rad] coning and first-harmonic flapping (eq. 25)
  double cl_coef = 0.0, cm_coef = 0.0;  //!< aerodynamic roll/pitch coefficients driving Pitt-Peters
  int element_evaluations = 0;   //!< blade elements evaluated (for benchmarks)
};

//! Linear response of one rotor evaluation to the hub's acceleration inputs (eq. 3 inertial terms).
//! Columns: [omega_dot_s (3), specific_force_s (3)] of RotorInput.
//! The load response is kept as a sum of outer products, load = sum_{k < rank} u_k g_k^T: an
//! individual blade's hub loads respond to the hub's acceleration through its flap acceleration and
//! its own inertia along one direction, so each blade adds one term (rank = blades); the revolution
//! average stores the matrix itself (u_k the unit vectors, g_k its rows, rank 6).
struct RotorAccelerationResponse {
  int rank = 0;
  Eigen::Matrix<double, 6, kRotorMaxBlades> u;  //!< load-space vectors u_k (columns 0..rank-1)
  Eigen::Matrix<double, 6, kRotorMaxBlades> g;  //!< input-space vectors g_k (columns 0..rank-1)
  //! d(beta_ddot)/d[...]: rows 0..n_flap()-1 (individual blades: per blade; average: beta_0, 1c, 1s).
  Eigen::Matrix<double, kRotorMaxBlades, 6> flap;
  //! d[force_s; moment_s] / d[omega_dot_s; specific_force_s] = sum_k u_k g_k^T.
  Eigen::Matrix<double, 6, 6> load() const {
    Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
    for (int k = 0; k < rank; ++k) m += u.col(k) * g.col(k).transpose();
    return m;
  }
};

class RotorModel {
 public:
  //! Validates and precomputes (mass integrals, quadrature, per-element constants).
  //! Throws InputError (via ConfigNode when loaded from a file) or std::invalid_argument.
  explicit RotorModel(RotorParams p);
  //! Loads data/rotors/*.yaml (see README.md for the format).
  static RotorModel load(const std::filesystem::path& file);
  static RotorModel from_config(const ConfigNode& n);

  //! A copy with other options / sense of rotation (e.g. the second, counter-rotating rotor).
  RotorModel with_options(const RotorOptions& o) const;
  RotorModel with_sense(int sense) const;
  //! A copy whose element kernel uses the given instruction-set level (tests and benchmarks; a
  //! level the CPU lacks falls back to the baseline). Results are bit-identical at every level.
  RotorModel with_simd_level(rotor_detail::SimdLevel level) const;
  //! A copy whose individual-blade evaluations take the blades one at a time (false) or all in one
  //! pass, one blade per lane (true, the default); the results are bit-identical (tests, benchmarks).
  RotorModel with_blade_pass(bool on) const;
  //! The instruction-set level of the element kernel (the widest available unless FDYN_SIMD=baseline).
  rotor_detail::SimdLevel simd_level() const { return simd_level_; }

  const RotorParams& params() const { return p_; }
  const BladeInertia& inertia() const { return inertia_; }
  double solidity() const { return solidity_; }   //!< sigma = N * int c dr / (pi R^2) (thrust-weighted: no, area)
  double disk_area() const { return kPi * p_.radius * p_.radius; }  //!< [m^2]
  //! Flap frequency squared [per rev^2] at rotor speed omega: 1 + e S_beta/I_beta + K/(I_beta Omega^2).
  double flap_nu2(double omega) const;

  //! Number of flap degrees of freedom in the state: n_blades (individual) or 3 (average).
  int n_flap() const { return p_.options.load_form == LoadForm::individual_blades ? p_.n_blades : 3; }
  //! Number of inflow states used: uniform/Drees 1, Pitt-Peters 3, BEMT 0.
  int n_inflow() const;
  //! Size of the packed state vector: 2 * n_flap() + n_inflow().
  int state_size() const { return 2 * n_flap() + n_inflow(); }
  void pack(const RotorState& s, double* x) const;    //!< [beta..., beta_dot..., inflow...]
  void unpack(const double* x, RotorState& s) const;
  //! Names of the packed states ("beta_0", "beta_dot_0", ..., "lambda_0") for vehicle signals.
  std::string state_name(int i) const;

  //! A reasonable initial state: zero flapping, inflow from momentum theory at the given thrust
  //! coefficient estimate (ct0 < 0: use ct of a level rotor at the input's collective).
  RotorState initial_state(const RotorInput& in) const;

  //! State derivatives (d beta/dt, d beta_dot/dt, d inflow/dt) and hub loads. Never allocates.
  //! With `accel` set, also acceleration_response() of the same state and input (sharing the
  //! blades' kinematics: cheaper than the two calls).
  void evaluate(const RotorState& x, const RotorInput& in, RotorState& xdot, RotorLoads& loads,
                RotorAccelerationResponse* accel = nullptr) const;
  //! The exact linear dependence of evaluate()'s hub loads and flap accelerations on
  //! in.omega_dot_s and in.specific_force_s (evaluate() is affine in them; no aerodynamics here,
  //! cheap). A vehicle uses it to solve the rotor/body acceleration coupling without iterating.
  void acceleration_response(const RotorState& x, const RotorInput& in, RotorAccelerationResponse& r) const;

 private:
  struct Element {
    double r = 0.0;        //!< [m] radial station
    double rho = 0.0;      //!< [m] r - e, arm about the hinge
    double rbar = 0.0;     //!< r/R
    double half_c_w = 0.0; //!< [m^2] 0.5 * chord * quadrature weight (dr)
    double twist = 0.0;    //!< [rad] twist(r) - twist(0.7 R)
    double sigma_local = 0.0;  //!< N c(r) / (pi R)
  };
  //! The element constants again as structure of arrays for the SIMD element kernel
  //! (rotor/blade_kernel.hpp), padded to a whole number of vectors.
  using ElementArrays = rotor_detail::ElementArrays;
  static constexpr int kPaddedElements = rotor_detail::kPaddedElements;
  static_assert(kPaddedElements >= kRotorMaxElements);
  struct BladeResult;
  struct InflowField;
  struct BladeTrig {  //!< no member initializers (stack arrays of kMaxAzimuth): set every field
    double cp, sp, cb, sb;  //!< cos/sin of the azimuth and of the flap angle
  };
  static constexpr int kMaxAzimuth = 360;  //!< n_azimuth limit (stack arrays of the revolution average)
  static constexpr int kAccelColumns = 6;  //!< the input columns (a whole number of two-lane vectors)
  struct AccelStation {  //!< one blade station's terms of acceleration_response()
    double er[3], n[3], dG[kAccelColumns], dQ[kAccelColumns];
  };
  //! The revolution average's load response as it is summed over the azimuth stations: row by row
  //! (columns contiguous, for the two-lane sums), stored as the response's rows at the end.
  struct AccelLoadSums {
    double row[6][kAccelColumns];
  };
  AccelStation accel_station(double cp, double sp, double cb, double sb) const;
  void accel_add_load(const AccelStation& st, const double* dbdd, double wgt, AccelLoadSums& sums) const;
  //! Individual blade k at azimuth cos/sin cp, sp and flap cos/sin cb, sb: its rank-one load term
  //! (column k of r.u, r.g) and its row of r.flap.
  void accel_blade(double cp, double sp, double cb, double sb, int k, RotorAccelerationResponse& r) const;
  void init(bool build_lookup = true);
  void blade_loads(const RotorInput& in, const BladeTrig& trig, double beta, double beta_dot,
                   const InflowField& inflow, BladeResult& out) const;
  //! The blade's element-independent terms (velocity coefficients, pitch, inflow) of blade_loads.
  void blade_input(const RotorInput& in, const BladeTrig& trig, double beta, double beta_dot, const InflowField& inflow,
                   rotor_detail::BladeKernelInput& out) const;
  //! Whether blade_loads runs the SIMD kernel (exact-angle theory, grid lookup, no BEMT).
  bool kernel_applies(const InflowField& inflow) const;

  RotorParams p_;
  BladeInertia inertia_;
  double solidity_ = 0.0;
  double k_delta3_ = 0.0;
  //! An individual blade's acceleration-response coefficients (accel_blade): ka = I_beta_a / I_beta,
  //! ks = S_beta / I_beta, c1 = int m r dr - S_beta ka, c2 = S_beta ks.
  struct AccelTerms {
    double ka, ks, c1, c2;
  };
  AccelTerms accel_terms_{};
  int n_el_ = 0;
  std::array<Element, kRotorMaxElements> el_{};
  ElementArrays el_soa_{};
  std::array<double, kRotorMaxBlades> blade_cos_{}, blade_sin_{};  //!< cos/sin(2 pi k / N)
  std::array<double, kMaxAzimuth> station_cos_{}, station_sin_{};  //!< cos/sin(2 pi j / n_azimuth)
  rotor_detail::SectionLookup lookup_;  //!< inlined airfoil lookup (built from p_.airfoil)
  rotor_detail::SimdLevel simd_level_ = rotor_detail::SimdLevel::baseline;
  rotor_detail::BladeKernel kernel_ = &rotor_detail::blade_kernel_baseline;  //!< element kernel of simd_level_
  //! The blade pass of individual-blade evaluations (all blades, one per lane); null: blade by blade.
  rotor_detail::BladePass blade_pass_ = &rotor_detail::blade_pass_baseline;
};

//! Solves the Glauert inflow equation (eq. 12) for the induced ratio lambda_i given CT, mu >= 0 and
//! lambda_c = mu tan(alpha): lambda_i * 2 sqrt(mu^2 + (lambda_c + lambda_i)^2) = CT. Bracketed
//! (bisection-safeguarded Newton) and bounded in iterations; never diverges. Where several roots
//! exist (windmill-brake region) it returns the smallest |lambda_i| (the momentum-theory windmill
//! branch); sign(lambda_i) = sign(CT). Returns 0 for CT = 0.
double solve_glauert_inflow(double ct, double mu, double lambda_c);
//! The same, with Newton started from `guess` when it lies inside the bracket (e.g. the previous
//! inflow state). The bracket always holds exactly one root (the smallest |lambda_i|, found from the
//! exact monotonic pieces of eq. 12), so the result does not depend on the guess.
double solve_glauert_inflow(double ct, double mu, double lambda_c, double guess);

//! Weight of the forward-flight form of the `paper` inflow at advance ratio mu: 0 up to mu = 0.10,
//! 1 from mu = 0.20 (the paper switches to Drees at mu = 0.15), smoothstep (C1) in between.
double paper_inflow_blend(double mu);
//! Effective induced-velocity factor of Prandtl's tip loss in axial flight: 1/B with the tip-loss
//! factor B = 1 - sqrt(2 CT)/N (Prandtl's approximation of eq. 16 integrated over the blade;
//! Leishman, Principles of Helicopter Aerodynamics, 2nd ed., sec. 3.3.8), B bounded to [0.8, 1].
double tip_loss_induced_factor(double ct, int n_blades);
//! Prandtl tip-loss factor (eq. 16) F = (2/pi) acos(exp(-N (1 - rbar) / (2 rbar phi))), phi [rad] > 0.
double prandtl_tip_loss(int n_blades, double rbar, double phi);

// ---- steady operating points (performance tool, tests, trim initial guesses) ------------------

struct RotorSteadyResult {
  RotorState state;        //!< converged (average form: harmonic flapping; individual: state at psi = 0)
  RotorLoads loads;        //!< revolution-mean loads
  int iterations = 0;
  double residual = 0.0;   //!< max |state derivative| scaled, at convergence
  bool converged = false;
};
//! Steady (periodic) solution at fixed hub kinematics. revolution_average: Newton on the harmonic
//! flapping and inflow states; individual_blades: time marching (RK4, n_azimuth steps per rev) until
//! periodic, loads averaged over the last revolution. Throws NumericalError when it fails.
RotorSteadyResult solve_steady(const RotorModel& m, const RotorInput& in, int max_revolutions = 80);

// ---- mounting on a vehicle ------------------------------------------------------------------

//! How a rotor is mounted on a vehicle. The shaft axes at tilt = tilt_ref are given by C_b_s0
//! (shaft -> body); tilting rotates them about tilt_axis_b (through the pivot) by (tilt - tilt_ref).
//! Tiltrotor convention: tilt_ref = 90 deg (helicopter mode, shaft along body +Y), tilt axis body +Z,
//! so tilt = 0 puts the shaft along body +X (airplane mode).
struct RotorMounting {
  Vec3 pivot_b = Vec3::Zero();          //!< [m] pivot (or hub if no tilt) in body axes, from the body reference point
  Vec3 hub_from_pivot_s = Vec3::Zero(); //!< [m] hub relative to the pivot, shaft axes
  Mat3 C_b_s0 = Mat3::Identity();       //!< shaft -> body at tilt_ref
  Vec3 tilt_axis_b = Vec3::UnitZ();     //!< unit vector, body axes
  double tilt_ref = 0.5 * kPi;          //!< [rad]
};
//! Reads {position: [x,y,z] m, shaft_orientation: {yaw, pitch, roll} deg (GOST sequence, shaft
//! axes relative to body axes at tilt_ref), hub_offset: [x,y,z] m, tilt_axis: [x,y,z],
//! tilt_ref: deg}. All optional except position.
RotorMounting load_rotor_mounting(const ConfigNode& n);

struct MountingPose {
  Mat3 C_bs = Mat3::Identity();  //!< shaft -> body at the current tilt
  Vec3 hub_b = Vec3::Zero();     //!< [m] hub position in body axes
};
MountingPose mounting_pose(const RotorMounting& m, double tilt);
//! The same pose from the cosine and sine of tilt and of m.tilt_ref (a caller that has them for
//! several rotors at one tilt angle; mounting_pose(m, tilt) is this with std::cos and std::sin).
MountingPose mounting_pose(const RotorMounting& m, double cos_tilt, double sin_tilt, double cos_ref, double sin_ref);

//! Body motion at the body reference point (body axes) -> hub kinematics in shaft axes.
//! tilt_rate/tilt_accel [rad/s, rad/s^2] add to the shaft's angular motion about the tilt axis.
//! specific_force_b: (a - g) at the reference point, body axes. Only the kinematic fields of `in`
//! are written (v_air_s, omega_s, omega_dot_s, specific_force_s).
void hub_kinematics(const RotorMounting& m, const MountingPose& pose, const Vec3& v_air_b, const Vec3& omega_b,
                    const Vec3& omega_dot_b, const Vec3& specific_force_b, double tilt_rate, double tilt_accel,
                    RotorInput& in);
//! Hub loads (shaft axes, about the hub) -> force and moment in body axes about the body reference point.
void loads_to_body(const MountingPose& pose, const RotorLoads& loads, Vec3& force_b, Vec3& moment_b);

}  // namespace fdyn
