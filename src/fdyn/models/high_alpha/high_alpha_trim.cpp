#include "fdyn/models/high_alpha/high_alpha_trim.hpp"

#include <cstdio>

#include "fdyn/io/errors.hpp"
#include "fdyn/models/high_alpha/high_alpha_study.hpp"

namespace fdyn {

namespace {
using HA = HighAlphaLongitudinal;
// Initial guesses of the level-flight trim (the shipped study's values: alpha 5 deg, phi 0,
// thrust 20 kN); the bounds are the study's.
constexpr double kAlphaGuess = 0.0872664626, kPhiGuess = 0.0, kThrustGuess = 2.0e4;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
}  // namespace

std::vector<std::string> HighAlphaTrim::condition_keys() const { return {"speed", "height"}; }

LinearizationChart HighAlphaTrim::chart(const Vehicle& v) const {
  const auto& sc = high_alpha::state_scales();
  return subset_chart(v, high_alpha::paper_states(), std::vector<double>(sc.begin(), sc.begin() + 6));
}

LinearModel HighAlphaTrim::linearize(const Vehicle& v, const VehicleTrim& t, const LinearizeRequest& r) const {
  if (r.rigid) throw InputError("linearize --rigid: the high-alpha model has no fast states to residualize");
  if (!r.outputs.empty()) {
    // C, D for chosen outputs: the generic chart linearization (same chart, same step rule).
    return chart_linearize(v, t.env, chart(v), t.x, t.u, r);
  }
  LinearModel lm = high_alpha::linearize_paper(dynamic_cast<const HA&>(v), t.env, t.x, t.u, r.relative_step, false);
  return lm;
}

VehicleTrim HighAlphaTrim::trim(const Vehicle& veh, const Environment& env, const ConfigNode& n,
                                const TrimRequest& req) const {
  const auto& v = dynamic_cast<const HA&>(veh);
  n.expect_keys(condition_keys());
  if (!n.has("speed")) n.fail("a trim condition with 'speed' (the airspeed of the level flight)");
  const double V = n["speed"].in_range(10.0, 600.0, Dim::velocity);
  const double H = n.has("height") ? n["height"].in_range(0.0, high_alpha::kMaxStudyHeight, Dim::length) : req.position_g.y();
  Environment e = env;
  if (e.gravity.hold_initial_height) e.gravity.reference_height = H;
  const high_alpha::Equilibrium B = high_alpha::trim_level_flight(v, e, V, H, kAlphaGuess, kPhiGuess, kThrustGuess);
  VehicleTrim out;
  out.env = e;
  out.x = B.x;
  out.u = B.u;
  out.x[HA::kXg] = req.position_g.x();
  out.converged = B.trim.converged;
  out.within_limits = B.trim.converged;
  out.residual_norm = B.trim.residual_norm;
  out.iterations = B.trim.iterations;
  out.evaluations = B.trim.evaluations;
  std::string binding;
  for (int i : B.trim.binding) {
    const auto& uk = B.problem.unknowns[static_cast<std::size_t>(i)];
    const bool lower = B.trim.z[i] <= uk.lower + 1e-9 * uk.scale;
    const double b = lower ? uk.lower : uk.upper;
    binding += (binding.empty() ? "" : ", ") + uk.name + " at its " + (lower ? "lower" : "upper") + " limit " +
               (uk.name == "thrust" ? fmt("%.4g N", b) : fmt("%.4g deg", rad2deg(b)));
  }
  out.status = B.trim.converged ? "ok" : binding.empty() ? "solver_failure" : "controls";
  out.message = B.trim.converged ? "trimmed"
                : binding.empty() ? "no trim found: " + B.trim.message
                                  : "no trim within the limits: " + binding + " binds";
  nlohmann::json& j = out.json;
  j["converged"] = out.converged;
  j["within_limits"] = out.within_limits;
  j["status"] = out.status;
  j["message"] = out.message;
  j["residual_norm"] = B.trim.residual_norm;
  j["iterations"] = B.trim.iterations;
  j["evaluations"] = B.trim.evaluations;
  j["solver"] = to_json(B.trim, B.problem);
  j["flight"] = {{"airspeed_m_s", V}, {"alpha_deg", rad2deg(B.x[HA::kAlpha])}, {"theta_deg", rad2deg(B.x[HA::kTheta])},
                 {"height_m", H}, {"x_sep", B.x[HA::kXsep]}};
  j["controls"] = {{"phi", B.u[HA::kPhi]}, {"thrust", B.u[HA::kThrust]}};
  for (Eigen::Index i = 0; i < out.x.size(); ++i) j["state"][v.states()[static_cast<std::size_t>(i)].name] = out.x[i];
  out.text = "# " + v.name() + ": " + out.message + "\n" + fmt("residual (scaled) %.3e", B.trim.residual_norm) +
             fmt("   iterations %.0f", B.trim.iterations) + fmt("   evaluations %.0f\n", B.trim.evaluations) +
             fmt("flight    V %.2f m/s", V) + fmt("  alpha %.4f", rad2deg(B.x[HA::kAlpha])) +
             fmt("  theta %.4f deg", rad2deg(B.x[HA::kTheta])) + fmt("  height %.1f m", H) +
             fmt("  x_sep %.5f\n", B.x[HA::kXsep]) + fmt("controls  phi %.4f deg", rad2deg(B.u[HA::kPhi])) +
             fmt("  thrust %.1f N\n", B.u[HA::kThrust]);
  out.summary = fmt("V %.2f m/s", V) + fmt(", height %.1f m", H);
  return out;
}

}  // namespace fdyn
