#include "fdyn/models/rigid_body/rigid_body_trim.hpp"

#include <cmath>
#include <cstdio>

#include "fdyn/io/errors.hpp"
#include "fdyn/models/rigid_body/earth_centred.hpp"
#include "fdyn/models/rigid_body/rigid_body_vehicle.hpp"

namespace fdyn {

namespace {
// Attitude bounds of the trim unknowns (away from the Euler singularity; physical sanity).
constexpr double kThetaMax = 1.5;   // [rad] about 86 deg
constexpr double kRollMax = 1.45;   // [rad] about 83 deg
constexpr double kTurnBankMax = 1.3;  // [rad] about 75 deg (the condition's bank)
// Lift-curve slope used for the initial alpha guess only [1/rad] (thin-aerofoil order of magnitude).
constexpr double kGuessLiftSlope = 4.0;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
}  // namespace

std::vector<std::string> RigidBodyTrim::condition_keys() const {
  return {"speed", "height", "climb_rate", "bank", "heading", "sideslip", "lateral"};
}

LinearizationChart RigidBodyTrim::chart(const Vehicle& v) const {
  const auto& rv = dynamic_cast<const RigidBodyVehicle&>(v);
  LinearizationChart c = rigid_body_chart(v, {true});  // the engine lag is the fast state
  if (rv.has_engine_state()) c.typical_scale.back() = std::max(1.0, 0.1 * rv.params().max_thrust);
  return c;
}

VehicleTrim RigidBodyTrim::trim(const Vehicle& veh, const Environment& env, const ConfigNode& n,
                                const TrimRequest& req) const {
  // Over a round Earth (earth_centred.hpp) the trim is steady flight relative to the local
  // normal axes: attitude fixed relative to them, Earth-relative velocity constant in them
  // (Coriolis, centripetal and transport-rate terms included), body rates = turn rate + Earth
  // rate + transport rate.
  const auto* ec = dynamic_cast<const EarthCentredVehicle*>(&veh);
  const auto& v = dynamic_cast<const RigidBodyVehicle&>(ec ? ec->inner() : veh);
  const RigidBodyParams& p = v.params();
  n.expect_keys(condition_keys());
  if (!n.has("speed")) n.fail("a trim condition with 'speed' (the airspeed of the steady flight)");
  const double V = n["speed"].in_range(1.0, p.max_airspeed, Dim::velocity);
  const double H_req = n.has("height") ? n["height"].number(Dim::length) : req.position_g.y();
  const Geodetic geo = ec ? ec->point_of(Vec3(req.position_g.x(), H_req, req.position_g.z())) : Geodetic{};
  const double H = ec ? geo.altitude : H_req;  // round Earth: height above the ellipsoid
  if (!env.atmosphere.in_range(H)) n.fail("a trim height inside the atmosphere model's range");
  const double climb = n.number_or("climb_rate", 0.0, Dim::velocity);
  if (std::abs(climb) >= V) n["climb_rate"].fail("a climb rate smaller in magnitude than the speed");
  const double bank = n.has("bank") ? n["bank"].in_range(-kTurnBankMax, kTurnBankMax, Dim::angle) : 0.0;
  const double psi = n.number_or("heading", 0.0, Dim::angle);
  const double beta = n.has("sideslip") ? n["sideslip"].in_range(-0.5, 0.5, Dim::angle) : 0.0;
  if (beta != 0.0 && bank != 0.0) n["sideslip"].fail("no sideslip in a coordinated turn (bank given)");
  if (p.area <= 0.0) n.fail("a vehicle with aerodynamics (this one has none, so no steady flight exists)");
  // lateral: fixed: the longitudinal trim (wings level, aileron and rudder at 0; unknowns alpha,
  // theta, throttle, elevator; residuals the axial, normal and pitch accelerations and the climb
  // rate), as a trim with the roll held prescribes; the lateral residuals are left as they are.
  const bool lateral_fixed = n.has("lateral") && n["lateral"].choice({"free", "fixed"}) == "fixed";
  if (lateral_fixed && bank != 0.0) n["lateral"].fail("'free' in a coordinated turn (bank given)");

  const double g = env.gravity.at(H);
  const double turn_rate = g * std::tan(bank) / V;  // [rad/s] right turn for bank > 0
  const bool engine = v.has_engine_state();
  const Vec3 r_g = ec ? Vec3(0.0, H, 0.0) : Vec3(req.position_g.x(), H, req.position_g.z());
  const double rho = env.atmosphere.at(H).density;
  const double qS = 0.5 * rho * V * V * p.area;
  const double W = p.mass.mass * g;
  const double a0 = std::clamp(W / std::cos(bank) / (qS * kGuessLiftSlope), p.alpha_range[0], p.alpha_range[1]);
  const double gam = std::asin(climb / V);

  TrimProblem pr;
  const auto& cr = p.control_range;
  const std::string u0n = v.inputs()[0].name;
  const double u0scale = p.propulsion.present ? 0.1 : std::max(1.0, 0.1 * p.max_thrust);
  pr.unknowns = {{"alpha", a0, p.alpha_range[0], p.alpha_range[1], 0.1},
                 {"theta", a0 + gam, -kThetaMax, kThetaMax, 0.1},
                 {"gamma", bank, -kRollMax, kRollMax, 0.1},
                 {u0n, 0.5 * (cr[0][0] + cr[0][1]) * 0.5, cr[0][0], cr[0][1], u0scale},
                 {"delta_e", std::clamp(0.0, cr[1][0], cr[1][1]), cr[1][0], cr[1][1], 0.1},
                 {"delta_a", std::clamp(0.0, cr[2][0], cr[2][1]), cr[2][0], cr[2][1], 0.1},
                 {"delta_r", std::clamp(0.0, cr[3][0], cr[3][1]), cr[3][0], cr[3][1], 0.1}};
  const double Tmax_here = p.propulsion.present ? v.max_thrust_at(H, V / env.atmosphere.at(H).speed_of_sound, env) : 0.0;
  if (engine) pr.unknowns.push_back({"engine_thrust", 0.25 * Tmax_here, 0.0, std::max(1.0, 1.5 * Tmax_here), std::max(1.0, 0.1 * p.max_thrust)});
  pr.residual_names = {"dV_x/dt / g", "dV_y/dt / g", "dV_z/dt / g", "domega_x/dt (rad/s^2)", "domega_y/dt (rad/s^2)",
                       "domega_z/dt (rad/s^2)", "(V_y,g - climb_rate) / V"};
  if (engine) pr.residual_names.push_back("dT/dt / T_SL (1/s)");
  const int nx = static_cast<int>(v.states().size());
  // The local state x13 (flat: the state itself) and the vehicle's state x.
  auto build = [&](const Vec& z, Vec& x13, Vec& x, Vec& u) {
    x13 = Vec::Zero(nx);
    RigidBodyState s;
    s.r_g = r_g;
    EulerAngles e;
    e.psi = psi;
    e.theta = z[1];
    e.gamma = z[2];
    s.q_gb = quat_normal_from_body(e);
    const Mat3 C_bg = s.C_bg();
    const double al = z[0];
    const Vec3 v_air_b(V * std::cos(al) * std::cos(beta), -V * std::sin(al) * std::cos(beta), V * std::sin(beta));
    s.v_b = v_air_b + C_bg * env.wind_at(0.0, r_g);
    Vec3 w_l(0.0, -turn_rate, 0.0);
    if (ec) w_l += ec->earth_rate_local(geo) + ec->transport_rate(geo, C_bg.transpose() * s.v_b);
    s.omega_b = C_bg * w_l;
    s.to(x13.data());
    if (engine) x13[rb::kSize] = z[7];
    x = ec ? ec->from_local(geo, x13) : x13;
    u = Vec(4);
    u << z[3], z[4], z[5], z[6];
  };
  Vec x13s, xs, us, xd(static_cast<Eigen::Index>(veh.states().size()));
  pr.residual = [&](const Vec& z, Vec& r) {
    build(z, x13s, xs, us);
    veh.derivatives(0.0, xs, us, env, xd);
    r.resize(static_cast<Eigen::Index>(pr.residual_names.size()));
    if (ec) {
      const RigidBodyState s = RigidBodyState::from(x13s.data());
      const Vec3 v_l = s.C_bg().transpose() * s.v_b;
      const Vec3 a_l = ec->local_acceleration(xs, xd) - Vec3(0.0, -turn_rate, 0.0).cross(v_l);
      r.head<3>() = s.C_bg() * a_l / g;
      r.segment<3>(3) = xd.segment<3>(rb::kOmega);
      r[6] = (v_l.y() - climb) / V;
      return;
    }
    r.head<3>() = xd.segment<3>(rb::kVel) / g;
    r.segment<3>(3) = xd.segment<3>(rb::kOmega);
    r[6] = (xd[rb::kPos + 1] - climb) / V;
    if (engine) r[7] = xd[rb::kSize] / std::max(1.0, p.max_thrust);
  };
  TrimSettings ts;
  ts.max_iterations = req.max_iterations;
  ts.tolerance = req.tolerance;
  ts.cancel = req.cancel;
  // The problem solved: all unknowns, or the longitudinal ones (lateral: fixed).
  std::vector<int> keep_z, keep_r;
  for (int i = 0; i < static_cast<int>(pr.unknowns.size()); ++i)
    if (!lateral_fixed || (i != 2 && i != 5 && i != 6)) keep_z.push_back(i);
  for (int i = 0; i < static_cast<int>(pr.residual_names.size()); ++i)
    if (!lateral_fixed || (i != 2 && i != 3 && i != 4)) keep_r.push_back(i);
  Vec z_full(static_cast<Eigen::Index>(pr.unknowns.size()));
  for (std::size_t i = 0; i < pr.unknowns.size(); ++i) z_full[static_cast<Eigen::Index>(i)] = pr.unknowns[i].initial;
  TrimProblem ps;
  for (int i : keep_z) ps.unknowns.push_back(pr.unknowns[static_cast<std::size_t>(i)]);
  for (int i : keep_r) ps.residual_names.push_back(pr.residual_names[static_cast<std::size_t>(i)]);
  Vec r_full;
  ps.residual = [&](const Vec& zs, Vec& rs) {
    Vec zf = z_full;
    for (std::size_t k = 0; k < keep_z.size(); ++k) zf[keep_z[k]] = zs[static_cast<Eigen::Index>(k)];
    pr.residual(zf, r_full);
    rs.resize(static_cast<Eigen::Index>(keep_r.size()));
    for (std::size_t k = 0; k < keep_r.size(); ++k) rs[static_cast<Eigen::Index>(k)] = r_full[keep_r[k]];
  };
  if (req.trace) ts.trace = [&](const TrimIterate& it) { req.trace(it, ps.residual_names); };
  TrimResult tr = solve_trim(ps, ts);
  {  // back to the full unknowns
    Vec zf = z_full;
    for (std::size_t k = 0; k < keep_z.size(); ++k) zf[keep_z[k]] = tr.z[static_cast<Eigen::Index>(k)];
    tr.z = zf;
    pr.residual(zf, r_full);
    tr.residual = r_full;  // every residual, the lateral ones too (reported, not solved with lateral: fixed)
    for (int& b : tr.binding) b = keep_z[static_cast<std::size_t>(b)];
  }

  VehicleTrim out;
  Vec x13;
  build(tr.z, x13, out.x, out.u);
  out.env = env;
  out.converged = tr.converged;
  out.within_limits = tr.converged;
  out.residual_norm = tr.residual_norm;
  out.iterations = tr.iterations;
  out.evaluations = tr.evaluations;
  // Binding limits in display units.
  std::string binding;
  for (int i : tr.binding) {
    const auto& uk = pr.unknowns[static_cast<std::size_t>(i)];
    const bool angle = uk.name != u0n && uk.name != "engine_thrust";
    const bool lower = tr.z[i] <= uk.lower + 1e-9 * uk.scale;
    const double b = lower ? uk.lower : uk.upper;
    binding += (binding.empty() ? "" : ", ") + uk.name + " at its " + (lower ? "lower" : "upper") + " limit " +
               (angle ? fmt("%.4g deg", rad2deg(b)) : fmt("%.4g", b) + (v.inputs()[0].unit == "N" && uk.name == u0n ? " N" : ""));
  }
  if (tr.converged) {
    out.status = "ok";
    out.message = "trimmed";
  } else if (!binding.empty()) {
    out.status = "controls";
    out.message = "no trim within the limits: " + binding + (tr.binding.size() > 1 ? " bind" : " binds") + " (residual " +
                  fmt("%.3e", tr.residual_norm) + ")";
  } else {
    out.status = "solver_failure";
    out.message = "no trim found: " + tr.message;
  }
  // Record.
  const RigidBodyState s = RigidBodyState::from(x13.data());
  const EulerAngles e = s.euler();
  const Vec3 v_air_b = s.v_b - s.C_bg() * env.wind_at(0.0, r_g);
  const AeroAngles aa = aero_angles(v_air_b);
  const double T = v.thrust(x13, out.u, env, 0.0);
  const Vec3 v_g = s.C_bg().transpose() * s.v_b;
  const double path = std::asin(std::clamp(v_g.y() / std::max(v_g.norm(), 1e-9), -1.0, 1.0));
  nlohmann::json& j = out.json;
  j["converged"] = out.converged;
  j["within_limits"] = out.within_limits;
  j["status"] = out.status;
  j["message"] = out.message;
  j["residual_norm"] = tr.residual_norm;
  j["iterations"] = tr.iterations;
  j["evaluations"] = tr.evaluations;
  j["solver"] = to_json(tr, pr);
  if (lateral_fixed) j["lateral"] = "fixed";
  j["flight"] = {{"airspeed_m_s", aa.airspeed}, {"alpha_deg", rad2deg(aa.alpha)}, {"beta_deg", rad2deg(aa.beta)},
                 {"theta_deg", rad2deg(e.theta)}, {"gamma_deg", rad2deg(e.gamma)}, {"psi_deg", rad2deg(e.psi)},
                 {"flight_path_deg", rad2deg(path)}, {"height_m", H}, {"climb_rate_m_s", v_g.y()},
                 {"turn_rate_deg_s", rad2deg(turn_rate)}, {"mach", aa.airspeed / env.atmosphere.at(H).speed_of_sound},
                 {"thrust_N", T}, {"load_factor", 1.0 / std::cos(bank)}};
  for (Eigen::Index i = 0; i < out.u.size(); ++i) j["controls"][v.inputs()[static_cast<std::size_t>(i)].name] = out.u[i];
  for (Eigen::Index i = 0; i < out.x.size(); ++i) j["state"][veh.states()[static_cast<std::size_t>(i)].name] = out.x[i];
  std::string t;
  t += "# " + v.name() + ": " + out.message + "\n";
  t += fmt("residual (scaled) %.3e", tr.residual_norm) + fmt("   iterations %.0f", tr.iterations) +
       fmt("   evaluations %.0f\n", tr.evaluations);
  t += fmt("flight    V %.2f m/s", aa.airspeed) + fmt("  alpha %.3f", rad2deg(aa.alpha)) + fmt("  beta %.3f", rad2deg(aa.beta)) +
       fmt("  theta %.3f", rad2deg(e.theta)) + fmt("  gamma %.3f", rad2deg(e.gamma)) + fmt("  psi %.3f deg\n", rad2deg(e.psi));
  t += fmt("          height %.1f m", H) + fmt("  climb %.3f m/s", v_g.y()) + fmt("  path %.3f deg", rad2deg(path)) +
       fmt("  turn rate %.4f deg/s", rad2deg(turn_rate)) + fmt("  Mach %.3f\n", j["flight"]["mach"].get<double>());
  t += "controls  " + u0n + (p.propulsion.present ? fmt(" %.5f", out.u[0]) : fmt(" %.1f N", out.u[0])) +
       fmt("  delta_e %.4f", rad2deg(out.u[1])) + fmt("  delta_a %.4f", rad2deg(out.u[2])) + fmt("  delta_r %.4f deg\n", rad2deg(out.u[3]));
  t += fmt("engine    thrust %.1f N\n", T);
  out.text = t;
  out.summary = fmt("V %.2f m/s", V) + fmt(", height %.1f m", H) + fmt(", climb %.2f m/s", climb) + fmt(", bank %.1f deg", rad2deg(bank));
  return out;
}

}  // namespace fdyn
