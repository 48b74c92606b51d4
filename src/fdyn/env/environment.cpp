#include "fdyn/env/environment.hpp"

#include <memory>

#include "fdyn/io/table_reader.hpp"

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

Vec3 WindProfile::at(double h) const {
  return Vec3(north.empty() ? 0.0 : north(h), up.empty() ? 0.0 : up(h), east.empty() ? 0.0 : east(h));
}

WindProfile read_wind_profile(const ConfigNode& n) {
  n.expect_keys({"north", "up", "east"});
  if (!n.has("north") && !n.has("up") && !n.has("east"))
    n.fail("a wind profile with at least one of north, up, east (tables of wind speed [m/s] vs height [m])");
  WindProfile w;
  if (auto t = n.get("north")) w.north = read_table1d(*t, Dim::length, Dim::velocity);
  if (auto t = n.get("up")) w.up = read_table1d(*t, Dim::length, Dim::velocity);
  if (auto t = n.get("east")) w.east = read_table1d(*t, Dim::length, Dim::velocity);
  return w;
}

Environment read_environment(const ConfigNode& n) {
  n.expect_keys({"atmosphere", "gravity", "wind_g", "wind_profile", "earth"});
  Environment e;
  if (auto a = n.get("atmosphere")) e.atmosphere = read_atmosphere(*a);
  if (auto g = n.get("gravity")) e.gravity = read_gravity(*g);
  if (auto w = n.get("wind_g")) e.wind_g = w->vec3(Dim::velocity);
  if (auto w = n.get("wind_profile")) {
    auto profile = std::make_shared<const WindProfile>(read_wind_profile(*w));
    e.wind_field = [profile](double, const Vec3& r_g) { return profile->at(r_g.y()); };
  }
  // `earth:` (env/earth.hpp) is read by the scenario loader, which flies a round Earth with
  // the Earth-centred vehicle wrapper (models/rigid_body/earth_centred.hpp).
  return e;
}

}  // namespace fdyn
