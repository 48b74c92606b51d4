#include "fdyn/models/tiltrotor/tiltrotor_linear.hpp"

#include "fdyn/io/errors.hpp"

namespace fdyn {

namespace {
// Typical magnitudes per unit for the eigenvector shares (modes()).
constexpr double kTypVelocity = 10.0, kTypAngle = 0.1, kTypRate = 0.1, kTypLength = 10.0, kTypTorque = 1000.0;
constexpr double kTypRotor = 0.01;

double typical_scale(const std::string& unit) {
  if (unit == "m/s") return kTypVelocity;
  if (unit == "rad") return kTypAngle;
  if (unit == "rad/s") return kTypRate;
  if (unit == "m") return kTypLength;
  if (unit == "N m") return kTypTorque;
  return kTypRotor;
}
}  // namespace

LinearizationChart tiltrotor_chart(const TiltrotorVehicle& v) {
  std::vector<ChartState> further;
  auto add = [&](int k, bool fast) {
    further.push_back({k, typical_scale(v.states()[static_cast<std::size_t>(k)].unit), fast});
  };
  add(tr::kDelta, false);  // the nacelle stays in the rigid model
  for (int k : {tr::kOmega, tr::kGovInt, tr::kEngineTorque}) add(k, true);
  for (int i = 0; i < 2 * v.rotor_state_size(); ++i) add(tr::kRotorStart + i, true);
  return rigid_body_chart_with(v, further);  // the rotor azimuth is dropped: averaged rotors do not see it
}

LinearModel linearize_tiltrotor(const TiltrotorVehicle& v, const Environment& env, const Vec& x0, const Vec& u0,
                                const TiltrotorLinearOptions& o) {
  if (load_form_of(v) != LoadForm::revolution_average)
    throw InputError("linearize: the tiltrotor must use revolution-average rotors (the individual-blade model is periodic)");
  LinearizeRequest r;
  r.relative_step = o.relative_step;
  r.rigid = o.rigid;
  r.outputs = o.outputs;
  return chart_linearize(v, env, tiltrotor_chart(v), x0, u0, r);
}

}  // namespace fdyn
