//! Eq. 3 of paper 000 in the vehicle: the flap equation sees the hub's true motion (body angular
//! acceleration, CG specific force transported to the hub, nacelle tilt), and the algebraic
//! coupling "rotor loads <-> body acceleration" is solved exactly in TiltrotorVehicle::evaluate().
//! Checks:
//!  - RotorModel::acceleration_response() equals central differences of evaluate() (evaluate() is
//!    affine in omega_dot_s and specific_force_s; tolerance 1e-7 relative), both load forms;
//!  - consistency: the accelerations the vehicle returns are the ones its rotors saw (the rotor
//!    re-evaluated with hub kinematics built in the test from xdot reproduces the loads, 1e-9);
//!  - a pull-up and a roll reversal from a 30 m/s helicopter-mode trim: the change of the coning
//!    and first-harmonic flap accelerations, hub thrust and hub moments between the full and the
//!    gravity-only ("unaccelerated": omega-dot = 0, CG specific force -g) forms against the small-flap closed
//!    form of eq. 3 written here (blade integrals from the rotor; tolerance 5 %: the closed form
//!    drops terms of order beta * in-plane acceleration).
#include <gtest/gtest.h>

#include <cmath>

#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"
#include "../support/tiltrotor_fixture.hpp"

namespace fdyn {
namespace {

RotorInput forward_flight_input() {
  RotorInput in;
  in.v_air_s = Vec3(40.0, -3.0, 2.0);
  in.omega_s = Vec3(0.2, -0.1, 0.3);
  in.omega_dot_s = Vec3(0.5, 0.2, -0.7);
  in.specific_force_s = Vec3(1.0, 12.0, -2.0);
  in.azimuth = 0.7;
  in.omega = 80.0;
  in.collective = deg2rad(8.0);
  in.cyclic_sin = deg2rad(-2.0);
  in.cyclic_cos = deg2rad(0.5);
  return in;
}

void check_response_against_differences(const RotorModel& m) {
  const RotorInput in0 = forward_flight_input();
  RotorState x = m.initial_state(in0);
  for (int k = 0; k < m.n_flap(); ++k) {
    x.beta[k] = 0.03 + 0.01 * k;
    x.beta_dot[k] = 0.2 - 0.1 * k;
  }
  RotorAccelerationResponse r;
  m.acceleration_response(x, in0, r);
  const Eigen::Matrix<double, 6, 6> A = r.load();
  for (int c = 0; c < 6; ++c) {
    RotorInput ip = in0, im = in0;
    const double h = 1.0;  // exact for an affine function; large to keep round-off small
    (c < 3 ? ip.omega_dot_s[c] : ip.specific_force_s[c - 3]) += h;
    (c < 3 ? im.omega_dot_s[c] : im.specific_force_s[c - 3]) -= h;
    RotorState dp, dm;
    RotorLoads lp, lm;
    m.evaluate(x, ip, dp, lp);
    m.evaluate(x, im, dm, lm);
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR((lp.force_s[j] - lm.force_s[j]) / (2 * h), A(j, c), 1e-7 * (1.0 + std::abs(A(j, c))))
          << "force " << j << " col " << c;
      EXPECT_NEAR((lp.moment_s[j] - lm.moment_s[j]) / (2 * h), A(3 + j, c), 1e-7 * (1.0 + std::abs(A(3 + j, c))))
          << "moment " << j << " col " << c;
    }
    for (int k = 0; k < m.n_flap(); ++k)
      EXPECT_NEAR((dp.beta_dot[k] - dm.beta_dot[k]) / (2 * h), r.flap(k, c), 1e-7 * (1.0 + std::abs(r.flap(k, c))))
          << "flap " << k << " col " << c;
  }
  // evaluate() with the response requested fills the same matrices (shared blade kinematics) and
  // leaves its own results unchanged: bit-identical.
  RotorAccelerationResponse r2;
  RotorState d1, d2;
  RotorLoads l1, l2;
  m.evaluate(x, in0, d1, l1);
  m.evaluate(x, in0, d2, l2, &r2);
  EXPECT_EQ(r2.rank, r.rank);
  EXPECT_TRUE(r2.u.leftCols(r.rank) == r.u.leftCols(r.rank) && r2.g.leftCols(r.rank) == r.g.leftCols(r.rank));
  EXPECT_TRUE(r2.flap == r.flap);
  EXPECT_TRUE(l2.force_s == l1.force_s && l2.moment_s == l1.moment_s && l2.torque == l1.torque);
  for (int k = 0; k < m.n_flap(); ++k) EXPECT_EQ(d2.beta_dot[k], d1.beta_dot[k]);
}

TEST(HubAcceleration, RotorResponseIsTheExactDerivativeIndividualBlades) {
  const RotorModel m = RotorModel::load(test::kTiltrotorFile.parent_path().parent_path() / "rotors/paper000_rotor.yaml");
  RotorOptions o = m.params().options;
  o.load_form = LoadForm::individual_blades;
  check_response_against_differences(m.with_options(o));
}

TEST(HubAcceleration, RotorResponseIsTheExactDerivativeRevolutionAverage) {
  const RotorModel m = RotorModel::load(test::kTiltrotorFile.parent_path().parent_path() / "rotors/paper000_rotor.yaml");
  RotorOptions o = m.params().options;
  o.load_form = LoadForm::revolution_average;
  check_response_against_differences(m.with_options(o));
}

struct Pair {
  TiltrotorVehicle full, simple;
};
const Pair& vehicles() {
  static const Pair p = [] {
    TiltrotorParams a = with_load_form(read_tiltrotor_params(ConfigNode::load_file(test::kTiltrotorFile)),
                                       LoadForm::revolution_average);
    TiltrotorParams b = a;
    a.hub_acceleration = true;
    b.hub_acceleration = false;
    return Pair{TiltrotorVehicle(a), TiltrotorVehicle(b)};
  }();
  return p;
}

const TiltrotorTrimResult& trim30() {
  static const TiltrotorTrimResult r = [] {
    TiltrotorTrimSpec s;
    s.airspeed = 30.0;
    s.delta = 0.5 * kPi;
    s.height = 100.0;
    return trim_tiltrotor(vehicles().full, Environment{}, s);
  }();
  return r;
}

//! Compares the full and the gravity-only evaluations of the same state and inputs against the
//! small-flap closed form of eq. 3.
void check_manoeuvre(const Vec& x, const Vec& u, const char* what) {
  const Environment env;
  const Pair& P = vehicles();
  TiltrotorEval ef, es;
  Vec xf(x.size()), xs(x.size());
  P.full.evaluate(0.0, x, u, env, ef, xf.data());
  P.simple.evaluate(0.0, x, u, env, es, xs.data());
  const RigidBodyState s = RigidBodyState::from(x.data());
  const double g = env.gravity.at(s.r_g.y());
  const Vec3 g_b = s.C_bg() * Vec3(0.0, -g, 0.0);
  const Vec3 w = s.omega_b;
  // Body accelerations from the state derivative (independent of the vehicle's internals).
  const Vec3 vdot(xf[rb::kVel], xf[rb::kVel + 1], xf[rb::kVel + 2]);
  const Vec3 wdot(xf[rb::kOmega], xf[rb::kOmega + 1], xf[rb::kOmega + 2]);
  const Vec3 f_cg = vdot + w.cross(s.v_b) - g_b;  // specific force a - g at the CG
  const int n_rot = P.full.rotor_state_size();
  for (int i = 0; i < 2; ++i) {
    const RotorModel& rm = *P.full.params().rotor[i];
    RotorMounting m = P.full.params().mounting[i];
    m.pivot_b -= ef.cg_b;
    const MountingPose pose = mounting_pose(m, ef.delta);
    const Vec3 r = pose.hub_b;
    const Mat3 C_sb = pose.C_bs.transpose();
    // Hub specific force and shaft angular acceleration (nacelles at rest in these states).
    const Vec3 f_hub = C_sb * (f_cg + wdot.cross(r) + w.cross(w.cross(r)));
    const Vec3 wd_s = C_sb * wdot;
    // The gravity-only form: CG specific force -g, omega-dot 0 (transported to the hub with omega).
    const Vec3 df = f_hub - C_sb * (-g_b + w.cross(w.cross(r)));
    EXPECT_NEAR((ef.hub_specific_force_s[i] - f_hub).norm(), 0.0, 1e-9 * (1.0 + f_hub.norm())) << what << i;
    EXPECT_NEAR((ef.hub_omega_dot_s[i] - wd_s).norm(), 0.0, 1e-9 * (1.0 + wd_s.norm())) << what << i;

    // Consistency of the exact elimination: the rotor evaluated with these hub kinematics gives
    // the loads the vehicle used.
    RotorInput in;
    hub_kinematics(m, pose, s.v_b - s.C_bg() * env.wind_at(0.0, s.r_g), w, wdot, f_cg, 0.0, 0.0, in);
    in.azimuth = x[tr::kAzimuth];
    in.omega = x[tr::kOmega];
    in.collective = ef.collective[i];
    in.cyclic_sin = ef.cyclic_sin[i];
    const AtmosphereState atm = env.atmosphere.at(s.r_g.y());
    in.density = atm.density;
    in.speed_of_sound = atm.speed_of_sound;
    RotorState rs, rd;
    RotorLoads L;
    rm.unpack(x.data() + tr::kRotorStart + i * n_rot, rs);
    rm.evaluate(rs, in, rd, L);
    EXPECT_NEAR((L.force_s - ef.rotor[i].force_s).norm(), 0.0, 1e-9 * L.force_s.norm()) << what << i;
    for (int k = 0; k < rm.n_flap(); ++k)
      EXPECT_NEAR(rd.beta_dot[k], xf[tr::kRotorStart + i * n_rot + rm.n_flap() + k], 1e-9 * (1.0 + std::abs(rd.beta_dot[k])))
          << what << " flap " << k;
    EXPECT_NEAR((L.moment_s - ef.rotor[i].moment_s).norm(), 0.0, 1e-6 * (1.0 + L.moment_s.norm())) << what << i;

    // Small-flap closed form of eq. 3: beta_ddot gains -(S_beta df_y + I_beta_a dG)/I_beta with
    // dG = -s wdot_x sin psi - wdot_z cos psi, i.e. coning -S_beta df_y/I_beta, 1c harmonic
    // +I_beta_a wdot_z/I_beta, 1s harmonic +s I_beta_a wdot_x/I_beta; hub shear -(S_beta dbeta_ddot
    // + int m r dr dG) along the shaft, hinge moment e e_r x shear.
    const BladeInertia& I = rm.inertia();
    const double sg = rm.params().sense, e = rm.params().hinge_offset, N = rm.params().n_blades;
    const double sa = I.s_beta + e * I.mass;
    // To first order in the flapping (n = -sin(beta) e_r + cos(beta) Y_s, beta = b0 + b1c cos psi +
    // b1s sin psi): mean f_n = f_y + (b1c f_x - s b1s f_z)/2, its 1c harmonic + b0 f_x, 1s - s b0 f_z.
    const int o = tr::kRotorStart + i * n_rot + 3;  // beta_dot derivatives of [b0, b1c, b1s]
    const double b0 = x[o - 3], b1c = x[o - 2], b1s = x[o - 1];
    const double dfn0 = df.y() + 0.5 * (b1c * df.x() - sg * b1s * df.z());
    const double dfn1c = b0 * df.x(), dfn1s = -sg * b0 * df.z();
    const double c0 = -I.s_beta * dfn0 / I.i_beta;
    const double g1c = -wd_s.z(), g1s = -sg * wd_s.x();
    const double c1c = -(I.s_beta * dfn1c + I.i_beta_a * g1c) / I.i_beta;
    const double c1s = -(I.s_beta * dfn1s + I.i_beta_a * g1s) / I.i_beta;
    const double tol_c0 = 0.05 * std::abs(c0) + 1e-3, tol_1 = 0.05 * std::hypot(c1c, c1s) + 1e-3;
    EXPECT_NEAR(xf[o] - xs[o], c0, tol_c0) << what << " coning, rotor " << i;
    EXPECT_NEAR(xf[o + 1] - xs[o + 1], c1c, tol_1) << what << " 1c, rotor " << i;
    EXPECT_NEAR(xf[o + 2] - xs[o + 2], c1s, tol_1) << what << " 1s, rotor " << i;
    const double dT = -N * I.s_beta * c0;  // mean of dG is zero
    EXPECT_NEAR(ef.rotor[i].force_s.y() - es.rotor[i].force_s.y(), dT, 0.05 * std::abs(dT) + 1.0) << what << i;
    // Hub moment through the hinge offset, e e_r x shear: of order e^2 (m - S_beta^2/I_beta) omega-dot.
    const double dMx = e * sg * 0.5 * N * (I.s_beta * c1s + sa * g1s);
    const double dMz = e * 0.5 * N * (I.s_beta * c1c + sa * g1c);
    const double tol_m = 0.05 * std::hypot(dMx, dMz) + 0.05;
    EXPECT_NEAR(ef.rotor[i].moment_s.x() - es.rotor[i].moment_s.x(), dMx, tol_m) << what << i;
    EXPECT_NEAR(ef.rotor[i].moment_s.z() - es.rotor[i].moment_s.z(), dMz, tol_m) << what << i;
    std::printf("%s rotor %d: d coning acc %.3f rad/s^2 (closed form %.3f), d thrust %.0f N (%.0f), "
                "d hub moment x %.1f N m (%.1f), z %.1f N m (%.1f)\n",
                what, i, xf[o] - xs[o], c0, ef.rotor[i].force_s.y() - es.rotor[i].force_s.y(), dT,
                ef.rotor[i].moment_s.x() - es.rotor[i].moment_s.x(), dMx,
                ef.rotor[i].moment_s.z() - es.rotor[i].moment_s.z(), dMz);
  }
}

TEST(HubAcceleration, PullUpMatchesTheClosedFormOfEq3) {
  const TiltrotorTrimResult& t = trim30();
  ASSERT_TRUE(t.converged) << t.message;
  Vec x = t.x, u = t.u;
  // Pull-up: pitch rate 20 deg/s nose up (GOST omega_z > 0 nose up) and 3 deg aft cyclic.
  x[rb::kOmega + 2] = deg2rad(20.0);
  u[tr::kLongCyclic] -= deg2rad(3.0);
  u[tr::kCollective] += deg2rad(3.0);
  check_manoeuvre(x, u, "pull-up");
}

TEST(HubAcceleration, RollReversalMatchesTheClosedFormOfEq3) {
  const TiltrotorTrimResult& t = trim30();
  ASSERT_TRUE(t.converged) << t.message;
  Vec x = t.x, u = t.u;
  // Roll reversal: rolling right at 30 deg/s with a full left differential-collective input.
  x[rb::kOmega] = deg2rad(-30.0);
  u[tr::kDiffCollective] += deg2rad(3.0);
  check_manoeuvre(x, u, "roll reversal");
}

TEST(HubAcceleration, TrimIsUnchangedInStraightLevelFlight) {
  // In unaccelerated flight the full form reduces to the gravity-only one: at the 30 m/s trim the
  // two evaluations agree (specific force = -g, omega-dot = 0 at the equilibrium), 1e-6 g.
  const TiltrotorTrimResult& t = trim30();
  ASSERT_TRUE(t.converged);
  TiltrotorEval es;
  Vec xs(t.x.size());
  vehicles().simple.evaluate(0.0, t.x, t.u, Environment{}, es, xs.data());
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(xs[rb::kVel + j], 0.0, 1e-6 * 9.81);
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(xs[rb::kOmega + j], 0.0, 1e-6);
}

}  // namespace
}  // namespace fdyn

namespace fdyn {
namespace {

// The nacelle-angle terms the vehicle stores for the ends of the nacelle range (helicopter and
// airplane mode: mass properties, rotor poses, schedules) give the same derivatives, bit for bit,
// as computing them in the evaluation: the same vehicle with a range wider by 5 deg on both sides
// (so 0 and 90 deg are inside it, not ends) evaluated at the same state and inputs.
TEST(TiltrotorNacelleEnds, StoredEndTermsEqualTheDirectEvaluation) {
  TiltrotorParams p = read_tiltrotor_params(ConfigNode::load_file(test::kTiltrotorFile));
  TiltrotorParams wide = p;
  wide.delta_min = p.delta_min - deg2rad(5.0);
  wide.delta_max = p.delta_max + deg2rad(5.0);
  const TiltrotorVehicle v(p), w(wide);
  Environment env;
  for (const double delta : {p.delta_min, p.delta_max}) {
    InitialCondition ic;
    ic.position_g = Vec3(0.0, 100.0, 0.0);
    ic.velocity_b = Vec3(delta < 0.5 ? 60.0 : 15.0, 0.5, -0.3);
    ic.extra = {{"delta_nacelle", delta}};
    Vec x = v.initial_state(ic, env);
    x(rb::kOmega) = 0.05;
    x(rb::kOmega + 1) = -0.03;
    x(rb::kOmega + 2) = 0.02;
    Vec u = v.default_input();
    u(tr::kNacelleCmd) = delta;  // nacelles at rest at the end of the range
    u(tr::kLongCyclic) = deg2rad(1.0);
    u(tr::kDiffCollective) = deg2rad(0.5);
    Vec dv(x.size()), dw(x.size());
    v.derivatives(0.3, x, u, env, dv);
    w.derivatives(0.3, x, u, env, dw);
    for (Eigen::Index i = 0; i < x.size(); ++i) EXPECT_EQ(dv(i), dw(i)) << "state " << i << " at delta " << delta;
  }
}

// More vertical tails than a vehicle file may give (parameters made in code): the fins' loads are
// the same fins' loads added up, six of them three times the two of the file (to round-off), with
// the first four of the six in the tails' common strip-kernel call and the others one at a time.
TEST(TiltrotorTails, MoreFinsThanTheFileLimitAreAllEvaluated) {
  const TiltrotorParams p = read_tiltrotor_params(ConfigNode::load_file(test::kTiltrotorFile));
  ASSERT_EQ(p.fins.size(), 2u);
  TiltrotorParams six = p;
  for (int copy = 0; copy < 2; ++copy) six.fins.insert(six.fins.end(), p.fins.begin(), p.fins.end());
  const TiltrotorVehicle v(p), w(six);
  Environment env;
  InitialCondition ic;
  ic.position_g = Vec3(0.0, 100.0, 0.0);
  ic.velocity_b = Vec3(40.0, 1.0, 4.0);  // sideslip: the fins carry load
  Vec x = v.initial_state(ic, env);
  x(rb::kOmega) = 0.1;
  x(rb::kOmega + 1) = -0.2;
  const Vec u = v.default_input();
  TiltrotorEval ev, ew;
  v.evaluate(0.0, x, u, env, ev, nullptr);
  w.evaluate(0.0, x, u, env, ew, nullptr);
  ASSERT_GT(ev.fins.force_b.norm(), 1.0);
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(ew.fins.force_b(j), 3.0 * ev.fins.force_b(j), 1e-12 * ev.fins.force_b.norm());
    EXPECT_NEAR(ew.fins.moment_b(j), 3.0 * ev.fins.moment_b(j), 1e-12 * ev.fins.moment_b.norm());
  }
}

}  // namespace
}  // namespace fdyn
