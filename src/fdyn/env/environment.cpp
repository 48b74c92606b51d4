#include "fdyn/env/environment.hpp"

namespace fdyn {

double Gravity::at(double h) const {
  if (model == Model::none) return 0.0;
  if (model == Model::constant) return g0;
  const double H = hold_initial_height ? reference_height : h;
  const double r = earth_radius / (earth_radius + H);
  return g0 * r * r;
}

Gravity read_gravity(const ConfigNode& n) {
  Gravity g;
  if (n.is_scalar()) {
    const auto m = n.choice({"none", "constant", "inverse_square"});
    g.model = m == "none" ? Gravity::Model::none : m == "constant" ? Gravity::Model::constant : Gravity::Model::inverse_square;
    return g;
  }
  n.expect_keys({"model", "g0", "earth_radius", "height"});
  const auto m = n["model"].choice({"none", "constant", "inverse_square"});
  g.model = m == "none" ? Gravity::Model::none : m == "constant" ? Gravity::Model::constant : Gravity::Model::inverse_square;
  if (n.has("g0")) g.g0 = n["g0"].in_range(0.1, 100.0, Dim::acceleration);
  if (n.has("earth_radius")) g.earth_radius = n["earth_radius"].positive(Dim::length);
  if (n.has("height")) {
    const auto h = n["height"];
    if (h.is_scalar() && h.string() == "current") {
      g.hold_initial_height = false;
    } else if (h.is_scalar() && h.string() == "initial") {
      g.hold_initial_height = true;  // reference_height set by the scenario from the initial state
    } else {
      h.fail("'current' (g at the current height) or 'initial' (g at the starting height, paper 001)");
    }
  }
  return g;
}

Environment read_environment(const ConfigNode& n) {
  n.expect_keys({"atmosphere", "gravity", "wind_g", "earth"});
  Environment e;
  if (auto a = n.get("atmosphere")) e.atmosphere = read_atmosphere(*a);
  if (auto g = n.get("gravity")) e.gravity = read_gravity(*g);
  if (auto w = n.get("wind_g")) e.wind_g = w->vec3(Dim::velocity);
  // `earth:` (env/earth.hpp) is read by the scenario loader, which flies a round Earth with
  // the Earth-centred vehicle wrapper (models/rigid_body/earth_centred.hpp).
  return e;
}

}  // namespace fdyn
