//! Design tool of the tiltrotor autopilot (plain program, not a benchmark):
//!   build/bench/autopilot_design [file]    -> gain / phase margins of every loop and the largest
//!                                             closed-loop eigenvalue real part at the design points
//! (The trim feed-forward tables of the autopilot file: scripts/autopilot_trim_tables.py.)
//! Aircraft: data/vehicles/tiltrotor_paper000.yaml with revolution-average rotors (the trim and
//! linearization form); sensors eq. 42, actuators eq. 41 as in the autopilot file.
#include "fdyn/build_info.hpp"
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fdyn/models/tiltrotor/autopilot_analysis.hpp"
#include "fdyn/models/tiltrotor/autopilot_design_points.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"

using namespace fdyn;

int main(int argc, char** argv) {
  const std::filesystem::path root = FDYN_SOURCE_DIR;
  const TiltrotorVehicle veh(with_load_form(
      read_tiltrotor_params(ConfigNode::load_file(root / "data/vehicles/tiltrotor_paper000.yaml")),
      LoadForm::revolution_average));
  Environment env;
  const std::filesystem::path file = argc > 1 ? std::filesystem::path(argv[1]) : root / "data/controllers/tiltrotor_autopilot.yaml";
  const AutopilotParams p = read_autopilot_params(ConfigNode::load_file(file), veh);
  std::printf("| point | loop | GM [dB] | at [rad/s] | PM [deg] | crossover [rad/s] | sampling lag at crossover [deg] |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  std::vector<std::pair<std::string, double>> eig;
  for (const auto& dp : autopilot_design_points()) {
    const DesignPointTrim t = trim_design_point(veh, env, dp);
    AutopilotAnalysisOptions o;
    if (dp.hover) o.frozen_states = {"azimuth"};  // the position is fed back in hover
    const AutopilotLinearResult r = analyze_autopilot(veh, env, p, t.refs, t.x, t.u, o);
    for (const auto& m : r.margins) {
      if (!m.active) continue;
      std::printf("| %s | %s | %s | %.2f | %.1f | %.2f | %.1f |\n", dp.name.c_str(), m.effector.c_str(),
                  m.phase_crossover > 0 ? std::to_string(m.gain_margin_db).substr(0, 5).c_str() : "inf",
                  m.phase_crossover, m.phase_margin_deg, m.crossover, rad2deg(0.5 * m.crossover * p.period));
    }
    eig.emplace_back(dp.name + (t.converged ? "" : " (trim not converged)"), r.max_real);
    if (argc > 2) {
      for (int i = 0; i < r.eigenvalues.size(); ++i)
        std::fprintf(stderr, "%s eig %.4f %+.4fi\n", dp.name.c_str(), r.eigenvalues(i).real(), r.eigenvalues(i).imag());
    }
  }
  std::printf("\n| point | largest closed-loop real part [1/s] |\n|---|---|\n");
  for (const auto& [n, v] : eig) std::printf("| %s | %.4f |\n", n.c_str(), v);
  return 0;
}
