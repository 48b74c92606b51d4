#include "fdyn/sim/scenario.hpp"
#include "fdyn/sim/scenario_files.hpp"

#include "fdyn/control/block_diagram.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_autopilot.hpp"
#include "fdyn/env/disturbances.hpp"
#include "fdyn/sim/schedule.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"

namespace fdyn {

namespace {
// Controller files dispatch on their `type:` (block_diagram by default).
std::shared_ptr<const Controller> load_controller_file(const ConfigNode& file, const Vehicle& v,
                                                       const std::optional<ConfigNode>& commands) {
  if (file.string_or("type", "block_diagram") == "tiltrotor_autopilot") return load_tiltrotor_autopilot(file, v, commands);
  return load_block_diagram(file, v, commands);
}
}  // namespace

InitialCondition read_initial_condition(const ConfigNode& n) {
  n.expect_keys({"position_g", "velocity_b", "velocity_g", "airspeed", "alpha", "beta", "attitude", "rates_b", "extra", "trim"});
  if (n.has("trim"))
    for (const char* k : {"velocity_b", "velocity_g", "airspeed", "alpha", "beta", "attitude", "rates_b"})
      if (n.has(k)) n[k].fail("no '" + std::string(k) + "' together with 'trim' (the trim sets the motion)");
  InitialCondition ic;
  if (auto p = n.get("position_g")) ic.position_g = p->vec3(Dim::length);
  int nv = 0;
  if (auto v = n.get("velocity_b")) ic.velocity_b = v->vec3(Dim::velocity), ++nv;
  if (auto v = n.get("velocity_g")) ic.velocity_g = v->vec3(Dim::velocity), ++nv;
  if (auto v = n.get("airspeed")) ic.airspeed = v->non_negative(Dim::velocity), ++nv;
  if (nv > 1) n.fail("only one of velocity_b, velocity_g or airspeed");
  if (!ic.airspeed && (n.has("alpha") || n.has("beta")))
    n.fail("alpha/beta only together with airspeed");
  if (auto a = n.get("alpha")) ic.alpha = a->in_range(-kPi, kPi, Dim::angle);
  if (auto b = n.get("beta")) ic.beta = b->in_range(-0.5 * kPi, 0.5 * kPi, Dim::angle);
  if (auto att = n.get("attitude")) {
    att->expect_keys({"theta", "psi", "gamma"});
    ic.attitude.theta = att->number_or("theta", 0.0, Dim::angle);
    ic.attitude.psi = att->number_or("psi", 0.0, Dim::angle);
    ic.attitude.gamma = att->number_or("gamma", 0.0, Dim::angle);
    if (std::abs(ic.attitude.theta) > 0.5 * kPi) (*att)["theta"].fail("a pitch angle from -90 to 90 deg");
  }
  if (auto w = n.get("rates_b")) ic.omega_b = w->vec3(Dim::angular_rate);
  if (auto e = n.get("extra"))
    for (const auto& k : e->keys()) ic.extra.emplace_back(k, (*e)[k].number());
  return ic;
}

Scenario load_scenario(const std::filesystem::path& file) { return load_scenario(ConfigNode::load_file(file)); }

Scenario load_scenario(const ConfigNode& root) {
  return load_scenario(root, [](const std::filesystem::path& f) { return ConfigNode::load_file(f); });
}

Scenario load_scenario(const ConfigNode& root, const ScenarioFileReader& read) {
  root.expect_keys({"name", "description", "vehicle", "duration", "output_rate", "integrator", "environment",
                    "geo_origin", "initial", "inputs", "input_rate", "metrics", "stop_when", "disturbances", "controller",
                    "commands", "dispersions"});  // dispersions: for `fdyn montecarlo` (sim/montecarlo.hpp)
  Scenario s;
  s.file = root.file();
  s.name = root.string_or("name", root.file().stem().string());
  s.description = root.string_or("description", "");
  s.vehicle_file = root["vehicle"].path();
  try {
    s.vehicle = load_vehicle(read(s.vehicle_file));
  } catch (const InputError& e) {
    throw InputError(std::string(e.what()) + "\n  (vehicle of scenario " + root["vehicle"].where() + ")");
  }
  s.run.duration = root["duration"].in_range(1e-6, 1e7, Dim::time);
  const double rate = root.has("output_rate") ? root["output_rate"].in_range(1e-3, 1e5, Dim::frequency) : 50.0;
  s.run.output_period = 1.0 / rate;
  if (auto st = root.get("stop_when")) {
    st->expect_keys({"height_below"});
    s.run.stop_below_height = (*st)["height_below"].number(Dim::length);
  }
  if (auto i = root.get("integrator")) s.run.integrator = read_integrator(*i);
  if (auto e = root.get("environment")) s.environment = read_environment(*e);
  if (auto g = root.get("geo_origin")) {
    g->expect_keys({"latitude", "longitude", "altitude"});
    s.geo_origin.latitude_deg = (*g)["latitude"].in_range(-89.0, 89.0);
    s.geo_origin.longitude_deg = (*g)["longitude"].in_range(-180.0, 180.0);
    s.geo_origin.altitude_m = g->number_or("altitude", 0.0, Dim::length);
  }
  std::optional<ConfigNode> trim;  // initial: {trim: {...}} (vehicle trim hook, README.md)
  if (auto i = root.get("initial")) s.initial = read_initial_condition(*i), trim = i->get("trim");
  if (trim && trim->has("height")) s.initial.position_g.y() = (*trim)["height"].number(Dim::length);
  if (trim && trim->has("speed")) s.initial.airspeed = (*trim)["speed"].non_negative(Dim::velocity);
  for (const auto& [k, v] : s.initial.extra)
    if (s.vehicle->state_index(k) < 0) {
      std::string list;
      for (const auto& st : s.vehicle->states()) list += (list.empty() ? "" : ", ") + st.name;
      root["initial"]["extra"][k].fail("the name of a state of vehicle '" + s.vehicle->name() + "' (" + list + ")");
    }
  if (s.environment.gravity.hold_initial_height) s.environment.gravity.reference_height = s.initial.position_g.y();
  if (!s.environment.atmosphere.in_range(s.initial.position_g.y()))
    root["initial"]["position_g"].fail("an initial height inside the atmosphere model's range");
  if (auto d = root.get("disturbances")) {
    DisturbanceDefaults dd;
    dd.altitude = s.initial.position_g.y();
    dd.airspeed = s.initial.airspeed  ? *s.initial.airspeed
                  : s.initial.velocity_b ? s.initial.velocity_b->norm()
                  : s.initial.velocity_g ? s.initial.velocity_g->norm()
                                         : -1.0;
    dd.duration = s.run.duration;
    // Nose direction in normal Earth axes at the start (GOST yaw: positive nose left).
    dd.flight_direction_g = Vec3(std::cos(s.initial.attitude.psi), 0.0, -std::sin(s.initial.attitude.psi));
    s.environment.wind_field = add_wind_fields(s.environment.wind_field, read_disturbances(*d, dd));
  }
  s.x0 = s.vehicle->initial_state(s.initial, s.environment);
  s.u0 = s.vehicle->default_input();
  if (trim) scenario_trim(*s.vehicle, *trim, s.environment, s.initial.position_g, s.x0, s.u0);
  const double input_period = 1.0 / (root.has("input_rate") ? root["input_rate"].in_range(1e-3, 1e5, Dim::frequency) : 100.0);
  if (auto in = root.get("inputs")) {
    auto sched = std::make_shared<InputSchedule>(read_input_schedule(*in, *s.vehicle), input_period);
    sched->apply(0.0, s.u0);
    s.controllers.push_back(sched);
  }
  if (root.has("commands") && !root.has("controller"))
    root["commands"].fail("no 'commands' without a 'controller'");
  if (auto c = root.get("controller"))
    s.controllers.push_back(load_controller_file(read(c->path()), *s.vehicle, root.get("commands")));
  if (auto m = root.get("metrics")) {
    s.metrics = read_metrics(*m);
    std::vector<Signal> cols = {{"t", "s"}};
    for (const auto& o : s.vehicle->outputs()) cols.push_back(o);
    for (const auto& c : s.controllers)
      for (const auto& o : c->outputs()) cols.push_back(o);
    for (const auto& i : s.vehicle->inputs()) cols.push_back(i);
    check_metric_columns(s.metrics, cols, *m);
  }
  return s;
}

}  // namespace fdyn
