#include "fdyn/aero/daveml_propulsion.hpp"

#include <cmath>

#include "fdyn/io/errors.hpp"

namespace fdyn {

DavemlPropulsion::DavemlPropulsion(const std::filesystem::path& file, const std::map<std::string, double>& overrides)
    : m_(DavemlModel::load(file)) {
  auto unit_of = [&](int i, const char* what) {
    const std::string u = m_.variables()[static_cast<std::size_t>(i)].units;
    const double f = daveml_unit_from_si(u);
    if (std::isnan(f)) throw InputError(file.string() + ": variable '" + what + "': unit '" + u + "' not understood");
    return f;
  };
  auto input = [&](std::initializer_list<const char*> names) {
    In in;
    for (const char* n : names)
      if ((in.var = m_.find(n)) >= 0) {
        in.scale = unit_of(in.var, n);
        break;
      }
    return in;
  };
  throttle_ = input({"powerLeverAngle"});
  height_ = input({"altitudeMSL", "altitudeMsl"});
  mach_ = input({"mach"});
  const std::array<const char*, 6> names = {"thrustBodyForce_X",     "thrustBodyForce_Y",      "thrustBodyForce_Z",
                                            "thrustBodyMoment_Roll", "thrustBodyMoment_Pitch", "thrustBodyMoment_Yaw"};
  for (std::size_t k = 0; k < names.size(); ++k)
    if ((out_[k] = m_.find(names[k])) >= 0) out_scale_[k] = 1.0 / unit_of(out_[k], names[k]);
  if (out_[0] < 0) throw InputError(file.string() + ": no output thrustBodyForce_X (the standard name of the thrust)");
  if (throttle_.var < 0) throw InputError(file.string() + ": no input powerLeverAngle (the throttle)");
  for (const auto& [k, v] : overrides) {
    const int i = m_.find(k);
    if (i < 0) throw InputError(file.string() + ": no variable '" + k + "' to set");
    held_.emplace_back(i, v);
  }
}

void DavemlPropulsion::loads(double throttle, double height, double mach, Vec3& F, Vec3& M) const {
  std::vector<std::pair<int, double>> in = held_;
  auto set = [&](const In& i, double x) {
    if (i.var >= 0) in.emplace_back(i.var, x * i.scale);
  };
  set(throttle_, throttle);
  set(height_, height);
  set(mach_, mach);
  const auto val = m_.evaluate(in);
  std::array<double, 6> o{};
  for (std::size_t k = 0; k < 6; ++k)
    if (out_[k] >= 0) o[k] = val[static_cast<std::size_t>(out_[k])] * out_scale_[k];
  // NED body (X fwd, Y right, Z down) to GOST body (X fwd, Y up, Z right).
  F = Vec3(o[0], -o[2], o[1]);
  M = Vec3(o[3], -o[5], o[4]);
}

}  // namespace fdyn
