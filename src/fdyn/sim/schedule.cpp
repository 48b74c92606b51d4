#include "fdyn/sim/schedule.hpp"

#include <algorithm>

namespace fdyn {

double ScheduledInput::at(double time) const {
  if (t.size() == 1 || time <= t.front()) return v.front();
  if (time >= t.back()) return v.back();
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  const std::size_t i = static_cast<std::size_t>(it - t.begin()) - 1;
  if (hold) return v[i];
  const double f = (time - t[i]) / (t[i + 1] - t[i]);
  return v[i] + f * (v[i + 1] - v[i]);
}

void InputSchedule::apply(double t, Vec& u) const {
  for (const auto& s : inputs_) u[s.index] = s.at(t);
}

void InputSchedule::update(double t, const Vec&, const Vec&, Vec&, Vec& u) const { apply(t, u); }

Dim dim_of_unit(const std::string& u) {
  if (u == "rad") return Dim::angle;
  if (u == "rad/s") return Dim::angular_rate;
  if (u == "N") return Dim::force;
  if (u == "N m") return Dim::moment;
  if (u == "m") return Dim::length;
  if (u == "m/s") return Dim::velocity;
  if (u == "W") return Dim::power;
  if (u == "s") return Dim::time;
  return Dim::none;
}

std::vector<ScheduledInput> read_input_schedule(const ConfigNode& n, const Vehicle& v, const Vec& u_initial) {
  std::vector<std::string> names;
  for (const auto& s : v.inputs()) names.push_back(s.name);
  n.expect_keys(names);
  std::vector<ScheduledInput> out;
  for (const auto& key : n.keys()) {
    ScheduledInput s;
    s.index = v.input_index(key);
    const Dim d = dim_of_unit(v.inputs()[static_cast<std::size_t>(s.index)].unit);
    const auto e = n[key];
    if (e.is_scalar()) {
      s.t = {0.0};
      s.v = {e.number(d)};
    } else {
      e.expect_keys({"t", "value", "interpolation", "about"});
      s.t = e["t"].numbers(Dim::time);
      s.v = e["value"].numbers(d);
      if (s.t.empty()) e["t"].fail("at least one time");
      if (s.t.size() != s.v.size())
        e["value"].fail("as many values as times (" + std::to_string(s.t.size()) + ")");
      for (std::size_t i = 1; i < s.t.size(); ++i)
        if (!(s.t[i] > s.t[i - 1])) e["t"].fail("strictly increasing times");
      if (e.has("interpolation")) s.hold = e["interpolation"].choice({"linear", "hold"}) == "hold";
      if (e.has("about") && e["about"].choice({"initial", "zero"}) == "initial" && s.index < u_initial.size())
        for (double& x : s.v) x += u_initial[s.index];
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace fdyn
