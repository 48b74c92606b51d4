#include "run_output.hpp"

#include <iostream>

#include "fdyn/io/errors.hpp"
#include "fdyn/models/registry.hpp"
#include "fdyn/output/exports.hpp"
#include "fdyn/output/report.hpp"

namespace fdyn::cli {

nlohmann::json run_summary(const Scenario& s, const RunResult& r) {
  nlohmann::json j;
  j["fdyn_version"] = FDYN_VERSION;
  j["scenario"] = {{"name", s.name}, {"file", s.file.string()}, {"description", s.description}};
  j["vehicle"] = {{"name", s.vehicle->name()}, {"type", s.vehicle->type()}, {"file", s.vehicle_file.string()}};
  j["simulated_time_s"] = r.t_final - s.run.t0;
  j["steps"] = r.stats.steps;
  j["rejected_steps"] = r.stats.rejected;
  j["derivative_evaluations"] = r.stats.evaluations;
  j["integrator"] = to_string(s.run.integrator.method);
  if (fixed_step(s.run.integrator.method)) j["integrator_step_s"] = s.run.integrator.step;
  j["wall_time_s"] = r.wall_seconds;
  j["real_time_factor"] = r.wall_seconds > 0 ? nlohmann::json((r.t_final - s.run.t0) / r.wall_seconds) : nlohmann::json(nullptr);
  j["interrupted"] = r.interrupted;
  j["stop_reason"] = r.stop_reason.empty() ? std::string("end of scenario duration") : r.stop_reason;
  nlohmann::json fin = nlohmann::json::object();
  if (r.history.rows() > 0) {
    const std::size_t last = r.history.rows() - 1;
    for (std::size_t c = 0; c < r.history.cols(); ++c)
      fin[r.history.columns[c].column()] = r.history.at(last, c);
  }
  j["final"] = fin;
  j["metrics"] = compute_metrics(s.metrics, r.history);
  bool pass = true;
  for (const auto& [k, v] : j["metrics"].items())
    if (v.contains("pass") && !v["pass"].get<bool>()) pass = false;
  j["metrics_pass"] = pass;
  return j;
}

void write_run_files(OutputDir& out, const Scenario& s, const RunResult& r, const nlohmann::json& summary) {
  out.write_csv("history.csv", r.history);
  out.write_json("summary.json", summary);
  ReportOptions ro;
  ro.title = s.name;
  ro.subtitle = s.description + " \u00b7 " + s.vehicle->name() + " (" + s.vehicle->type() + ")";
  ro.vehicle = s.vehicle->type() == "tiltrotor" ? "rotorcraft" : "fixedwing";
  try {
    write_report(out, r.history, summary, ro);
  } catch (const InputError&) {
    throw;  // e.g. report.html would overwrite an input file: refuse the run's output
  } catch (const std::runtime_error& e) {
    std::cerr << "fdyn: warning: report.html not written: " << e.what() << "\n";
  }
  write_trajectory_exports(out, {{s.name, &r.history}}, {s.geo_origin, "2023-06-01T09:00:00Z", s.name, model_registry().kit_of(*s.vehicle).acmi_model});
}

}  // namespace fdyn::cli
