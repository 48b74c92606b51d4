#include "fdyn/models/tiltrotor/tiltrotor_trim_spec.hpp"

#include <cstdarg>
#include <cstdio>

#include "fdyn/io/errors.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_linear.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"

namespace fdyn {

namespace {
void appendf(std::string& s, const char* f, ...) {
  char b[512];
  va_list ap;
  va_start(ap, f);
  std::vsnprintf(b, sizeof b, f, ap);
  va_end(ap);
  s += b;
}

std::string trim_table(const TiltrotorVehicle& v, const TiltrotorTrimResult& r) {
  const nlohmann::json j = to_json(v, r);
  const auto& f = j["flight"];
  std::string t;
  appendf(t, "# %s (%s rotors): %s\n", v.name().c_str(), j["rotor_load_form"].get<std::string>().c_str(), r.message.c_str());
  appendf(t, "residual (scaled) %.3e   iterations %d   evaluations %d\n", r.residual, r.iterations, r.evaluations);
  appendf(t, "flight    V %.2f m/s  alpha %.3f  beta %.3f  theta %.3f  gamma %.3f  psi %.3f deg\n",
          f["airspeed_m_s"].get<double>(), f["alpha_deg"].get<double>(), f["beta_deg"].get<double>(),
          f["theta_deg"].get<double>(), f["gamma_deg"].get<double>(), f["psi_deg"].get<double>());
  appendf(t, "          height %.1f m  climb %.3f m/s  turn rate %.4f deg/s  nacelle %.2f deg  rotor %.1f rpm\n",
          f["height_m"].get<double>(), f["climb_rate_m_s"].get<double>(), f["turn_rate_deg_s"].get<double>(),
          f["nacelle_deg"].get<double>(), f["rotor_speed_rpm"].get<double>());
  appendf(t, "controls ");
  for (int i = 0; i < tr::kNacelleCmd; ++i) appendf(t, " %s %.4f", v.inputs()[i].name.c_str(), rad2deg(r.u(i)));
  appendf(t, "  (deg)\n");
  appendf(t, "power     required %.1f kW (left %.1f, right %.1f)  available %.1f kW\n", r.power_required / 1e3,
          r.eval.rotor[0].power / 1e3, r.eval.rotor[1].power / 1e3, r.power_available / 1e3);
  for (int i = 0; i < 2; ++i)
    appendf(t, "rotor %-5s thrust %.1f N  torque %.1f N m  a0 %.3f  a1 %.3f  b1 %.3f deg  lambda_i %.5f\n",
            i == 0 ? "left" : "right", r.eval.rotor[i].thrust, r.eval.rotor[i].torque, rad2deg(r.eval.rotor[i].a0),
            rad2deg(r.eval.rotor[i].a1), rad2deg(r.eval.rotor[i].b1), r.eval.rotor[i].lambda_i);
  appendf(t, "wing      cl %.4f  lift %.1f N  alpha_eff_max %.2f deg  wash fraction %.3f\n", r.eval.wing_cl,
          r.eval.wing.force_b.y(), rad2deg(r.eval.wing_alpha_eff_max), r.eval.wash_fraction);
  if (load_form_of(v) == LoadForm::individual_blades)
    appendf(t, "periodic  error %.2e  mean accel (%.2e, %.2e, %.2e) m/s^2  mean ang accel (%.2e, %.2e, %.2e) rad/s^2\n",
            r.periodic_error, r.mean_accel_b.x(), r.mean_accel_b.y(), r.mean_accel_b.z(), r.mean_ang_accel_b.x(),
            r.mean_ang_accel_b.y(), r.mean_ang_accel_b.z());
  appendf(t, "state    ");
  for (Eigen::Index i = 0; i < r.x.size(); ++i) appendf(t, " %s=%.6g", v.states()[static_cast<std::size_t>(i)].name.c_str(), r.x(i));
  appendf(t, "\n");
  return t;
}
}  // namespace

std::vector<std::string> TiltrotorTrim::condition_keys() const {
  return {"speed", "nacelle", "height", "climb_rate", "bank", "heading", "sideslip", "elevator"};
}

LinearizationChart TiltrotorTrim::chart(const Vehicle& v) const {
  return tiltrotor_chart(dynamic_cast<const TiltrotorVehicle&>(v));
}

LinearModel TiltrotorTrim::linearize(const Vehicle& v, const VehicleTrim& t, const LinearizeRequest& r) const {
  const auto& tv = dynamic_cast<const TiltrotorVehicle&>(t.vehicle ? *t.vehicle : v);
  TiltrotorLinearOptions o;
  o.relative_step = r.relative_step;
  o.rigid = r.rigid;
  o.outputs = r.outputs;
  return linearize_tiltrotor(tv, t.env, t.x, t.u, o);
}

VehicleTrim TiltrotorTrim::trim(const Vehicle& veh, const Environment& env, const ConfigNode& n,
                                const TrimRequest& req) const {
  const auto& v0 = dynamic_cast<const TiltrotorVehicle&>(veh);
  std::shared_ptr<const TiltrotorVehicle> over;
  if (!req.load_form.empty()) {
    LoadForm f;
    try {
      f = load_form_from_string(req.load_form);
    } catch (const std::invalid_argument&) {
      throw InputError("--load-form: expected individual_blades or revolution_average, got '" + req.load_form + "'");
    }
    if (f != load_form_of(v0)) over = std::make_shared<const TiltrotorVehicle>(with_load_form(v0.params(), f));
  }
  const TiltrotorVehicle& v = over ? *over : v0;
  TiltrotorTrimSpec s = read_trim_spec(n, req.position_g.y());
  s.north = req.position_g.x();
  s.east = req.position_g.z();
  s.trace = req.trace;
  s.cancel = req.cancel;
  const TiltrotorTrimResult r = trim_tiltrotor(v, env, s);
  VehicleTrim out;
  out.vehicle = over;
  out.env = env;
  out.x = r.x;
  out.u = r.u;
  out.converged = r.converged;
  out.within_limits = r.within_limits;
  out.status = r.status;
  out.message = r.message;
  out.residual_norm = r.residual;
  out.iterations = r.iterations;
  out.evaluations = r.evaluations;
  out.json = to_json(v, r);
  out.text = trim_table(v, r);
  appendf(out.summary, "V %.2f m/s, nacelle %.1f deg", RigidBodyState::from(r.x.data()).v_b.norm(), rad2deg(s.delta));
  return out;
}

}  // namespace fdyn
