// Generic trim and linearize for every vehicle type (analysis/trim_spec.hpp).
// References: (1) the equilibrium itself (the state derivatives evaluated independently of the
// solver at the returned point); (2) the classical short-period approximation (e.g. Etkin &
// Reid, "Dynamics of Flight", sec. 8.6; Stevens & Lewis sec. 4.4) written here from stability
// derivatives taken from the F-16 tables by differences:
//   s^2 - (Z_a/V + M_q) s + (Z_a M_q / V - M_a) = 0,
//   Z_a = -(q S / m)(C_L_alpha + C_D), M_a = q S c C_m_alpha / I, M_q = q S c (c / V) m_z^omega_bar / I
// (GOST omega_z_bar = omega_z b_A / V); tolerance 10 % on frequency and damping.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "../support/test_util.hpp"
#include "fdyn/analysis/modes.hpp"
#include "fdyn/models/high_alpha/high_alpha_study.hpp"
#include "fdyn/models/registry.hpp"
#include "fdyn/models/rigid_body/rigid_body_vehicle.hpp"

namespace fdyn {
namespace {

VehicleTrim trim_of(const Vehicle& v, const std::string& cond, const Environment& env = {}) {
  const ConfigNode n = ConfigNode::parse_string(cond, "test");
  return trim_specification(v).trim(v, env, n, TrimRequest{});
}

//! Largest scaled derivative of the dynamic states at (x, u), computed here from the model.
double rigid_body_imbalance(const Vehicle& v, const VehicleTrim& t, double climb) {
  Vec xd(t.x.size());
  v.derivatives(0.0, t.x, t.u, t.env, xd);
  double m = std::abs(xd[rb::kPos + 1] - climb) / 100.0;
  for (int i = 0; i < 3; ++i) m = std::max({m, std::abs(xd[rb::kVel + i]) / 9.81, std::abs(xd[rb::kOmega + i])});
  for (Eigen::Index i = rb::kSize; i < xd.size(); ++i) m = std::max(m, std::abs(xd[i]) / 1e5);
  return m;
}

const std::string kF16 = "data/vehicles/f16_tabulated.yaml";

TEST(GenericTrim, F16TrimsAcrossItsEnvelope) {
  const VehiclePtr v = load_vehicle(test::source_path(kF16));
  for (double V : {130.0, 250.0})
    for (double H : {0.0, 10000.0})
      for (const char* extra : {"", ", climb_rate: 10", ", bank: 30"}) {
        const std::string c = "{speed: " + std::to_string(V) + ", height: " + std::to_string(H) + extra + "}";
        const VehicleTrim t = trim_of(*v, c);
        ASSERT_TRUE(t.converged) << c << ": " << t.message;
        EXPECT_LE(t.residual_norm, 1e-8) << c;
        EXPECT_LT(rigid_body_imbalance(*v, t, std::string(extra).find("climb") != std::string::npos ? 10.0 : 0.0), 1e-8) << c;
        // A coordinated turn: zero sideslip and the kinematic turn rate g tan(30 deg) / V.
        if (std::string(extra).find("bank") != std::string::npos) {
          EXPECT_NEAR(t.json["flight"]["beta_deg"].get<double>(), 0.0, 1e-9) << c;
          EXPECT_NEAR(deg2rad(t.json["flight"]["turn_rate_deg_s"].get<double>()), t.env.gravity.at(H) * std::tan(deg2rad(30)) / V, 1e-12);
        }
      }
}

TEST(GenericTrim, EveryShippedVehicleTypeTrims) {
  // high_alpha_longitudinal at the study's point B, in the study's environment.
  const VehiclePtr ha = load_vehicle(test::source_path("data/vehicles/su27_high_alpha.yaml"));
  const VehicleTrim b = trim_of(*ha, "{speed: 138, height: 5000}", high_alpha::paper_environment(5000.0));
  ASSERT_TRUE(b.converged) << b.message;
  EXPECT_LE(b.residual_norm, 1e-8);
  // One solver: the study's own trim gives the same point.
  const auto& hv = dynamic_cast<const HighAlphaLongitudinal&>(*ha);
  const auto B = high_alpha::trim_level_flight(hv, high_alpha::paper_environment(5000.0), 138, 5000, deg2rad(5), 0, 2e4);
  EXPECT_NEAR(b.x[HighAlphaLongitudinal::kAlpha], B.x[HighAlphaLongitudinal::kAlpha], 1e-12);
  EXPECT_NEAR(b.u[HighAlphaLongitudinal::kThrust], B.u[HighAlphaLongitudinal::kThrust], 1e-6);
  // tiltrotor airplane-mode cruise (revolution-average rotors).
  const VehiclePtr tr = load_vehicle(test::source_path("data/vehicles/tiltrotor_paper000.yaml"));
  TrimRequest req;
  req.load_form = "revolution_average";
  const VehicleTrim t = trim_specification(*tr).trim(*tr, Environment{}, ConfigNode::parse_string("{speed: 80, nacelle: 0, height: 100}", "t"), req);
  ASSERT_TRUE(t.converged) << t.message;
  EXPECT_LE(t.residual_norm, 1e-8);
}

TEST(GenericTrim, F16LinearizationShowsTheClassicalModes) {
  const VehiclePtr v = load_vehicle(test::source_path(kF16));
  const VehicleTrim t = trim_of(*v, "{speed: 200, height: 3000}");
  ASSERT_TRUE(t.converged);
  const auto& spec = trim_specification(*v);
  const LinearModel lm = spec.linearize(*v, t, LinearizeRequest{});
  EXPECT_EQ(lm.A.rows(), 11);  // y_g, V_x, V_y, V_z, theta, psi, gamma, omega (3), engine_thrust
  const auto md = modes(lm.A, lm.states, spec.modal_scales(*v, lm));
  const auto names = airplane_mode_names(md, lm.states);
  for (const char* want : {"short period", "phugoid", "Dutch roll", "roll", "spiral"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  // Short period against the classical approximation from the table derivatives.
  const auto& p = dynamic_cast<const RigidBodyVehicle&>(*v).params();
  const double alpha = deg2rad(t.json["flight"]["alpha_deg"].get<double>()), de = t.u[1];
  const double da = 1e-4;
  auto coef = [&](const AeroCoefficient& c, double a, double wz) {
    std::array<double, AeroCoefficient::kVarCount> vars{};
    vars[AeroCoefficient::kDeltaE] = de;
    vars[AeroCoefficient::kOmegaZBar] = wz;
    return c.eval(a, 0.0, vars);
  };
  auto CL = [&](double a) { return coef(p.force[1], a, 0) * std::cos(a) + coef(p.force[0], a, 0) * std::sin(a); };
  auto CD = [&](double a) { return -(coef(p.force[0], a, 0) * std::cos(a) - coef(p.force[1], a, 0) * std::sin(a)); };
  const double CLa = (CL(alpha + da) - CL(alpha - da)) / (2 * da);
  // Pitching moment about the CG: the data's m_z is about the reference point; the CG lies
  // dx = x_cg - x_ref ahead of it, so m_z,cg = m_z,ref - (dx / b_A) C_Y (body normal force).
  const double dx = p.cg_b.x() - p.aero_ref_b.x();
  auto Cm = [&](double a, double wz) { return coef(p.moment[2], a, wz) - dx / p.chord * coef(p.force[1], a, wz); };
  const double Cma = (Cm(alpha + da, 0) - Cm(alpha - da, 0)) / (2 * da);
  const double mzq = (Cm(alpha, 1e-3) - Cm(alpha, -1e-3)) / 2e-3;
  const double V = 200, rho = t.env.atmosphere.at(3000).density, qS = 0.5 * rho * V * V * p.area, c = p.chord;
  const double Iz = p.mass.inertia(2, 2), m = p.mass.mass;
  const double Za = -(qS / m) * (CLa + CD(alpha)), Ma = qS * c * Cma / Iz, Mq = qS * c * (c / V) * mzq / Iz;
  const double wn = std::sqrt(Za * Mq / V - Ma), zeta = -(Za / V + Mq) / (2 * wn);
  const auto sp = std::find(names.begin(), names.end(), "short period") - names.begin();
  ASSERT_LT(static_cast<std::size_t>(sp), md.size());
  EXPECT_NEAR(md[static_cast<std::size_t>(sp)].natural_frequency, wn, 0.1 * wn);
  EXPECT_NEAR(md[static_cast<std::size_t>(sp)].damping_ratio, zeta, 0.1 * zeta);
}

TEST(GenericTrim, UnreachableConditionNamesTheBindingLimit) {
  // 60 m/s at 10 km needs a lift coefficient of about 4.4: beyond the elevator's / alpha's range.
  const auto r = test::run_fdyn("trim " + test::source_path(kF16).string() + " -V 60 -H 10000 -q");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("bind"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("limit"), std::string::npos) << r.output;
}

TEST(GenericTrim, F16TrimFedToRunStaysPut) {
  // 30 s from the trim, RK4 at 5 ms: an equilibrium of the continuous model is a fixed point
  // of every RK stage, so the drift is the trim residual (<= 1e-10 scaled) amplified by the
  // unstable spiral/phugoid roots. Bound: |dV| < 1e-3 m/s, |d alpha| < 1e-4 deg, |d height| < 1e-2 m.
  test::TempDir d;
  const auto f = d.write("s.yaml", "vehicle: " + test::source_path(kF16).string() +
                                       "\nduration: 30\noutput_rate: 1\nintegrator: {method: rk4, step: 0.005}\n"
                                       "initial: {position_g: [0, 5000, 0], trim: {speed: 200, height: 5000}}\n"
                                       "metrics:\n"
                                       "  - {name: dV, of: V, stat: range, limit: {max: 1.0e-3}}\n"
                                       "  - {name: dalpha, of: alpha, stat: range, limit: {max: 1.0e-4}}\n"
                                       "  - {name: dH, of: y_g, stat: range, limit: {max: 1.0e-2}}\n");
  const auto r = test::run_fdyn("run " + f.string() + " --out " + (d.path() / "out").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
}

TEST(GenericTrim, LinearizeCommandWritesJsonAndMatlabForEveryType) {
  test::TempDir d;
  auto r = test::run_fdyn("linearize " + test::source_path(kF16).string() + " -V 200 -H 3000 -q --json " +
                          (d.path() / "f.json").string() + " --matlab " + (d.path() / "f.m").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream in(d.path() / "f.json");
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j["A"].size(), 11u);
  EXPECT_TRUE(std::filesystem::exists(d.path() / "f.m"));
  r = test::run_fdyn("linearize " + test::source_path("data/vehicles/su27_high_alpha.yaml").string() +
                     " -V 138 -H 5000 --environment " + test::source_path("data/studies/high_alpha.yaml").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = test::run_fdyn("trim " + test::source_path(kF16).string() + " -V 200 --nacelle 0");
  EXPECT_EQ(r.exit_code, 2) << r.output;  // a condition the type does not accept
}

}  // namespace
}  // namespace fdyn
