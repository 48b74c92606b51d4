//! Real-time factor of the five paper-000 flight cases (data/scenarios/tiltrotor_case*.yaml, the
//! paper's law), run loop only (no start-up, no output files), on one core:
//!   individual blades (the vehicle file's fidelity, the scenarios' integrator) and
//!   revolution-average rotors (RK4 10 ms).
//! Plain program: prints a markdown table (simulated time / wall time), which docs/autopilot.md
//! shows (bench/results/autopilot_rtf.md, copied by bench/update_docs.py).
#include "fdyn/build_info.hpp"
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "fdyn/sim/scenario.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"
#include "fdyn/models/registry.hpp"

using namespace fdyn;

int main(int argc, char** argv) {
  const std::filesystem::path dir = std::filesystem::path(FDYN_SOURCE_DIR) / "data/scenarios";
  std::vector<std::string> cases = {"tiltrotor_case1_conversion.yaml", "tiltrotor_case2_box.yaml",
                                    "tiltrotor_case3_turns.yaml", "tiltrotor_case4_spirals.yaml",
                                    "tiltrotor_case5_hover_climb.yaml"};
  if (argc > 1) cases = {argv[1]};
  const IntegratorSettings policy = load_scenario(dir / cases.front()).run.integrator;
  std::printf("| case | simulated [s] | individual blades (%s %g ms): wall [s] | RTF | revolution average (rk4 10 ms): wall [s] | RTF |\n",
              to_string(policy.method), 1e3 * policy.step);
  std::printf("|---|---|---|---|---|---|\n");
  for (const auto& c : cases) {
    const Scenario s = load_scenario(dir / c);
    auto t0 = std::chrono::steady_clock::now();
    const RunResult r1 = simulate(*s.vehicle, s.environment, s.x0, s.u0, s.controllers, s.run);
    const double w1 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto* tv = dynamic_cast<const TiltrotorVehicle*>(s.vehicle.get());
    const TiltrotorVehicle avg(with_load_form(tv->params(), LoadForm::revolution_average));
    RunSettings rs = s.run;
    rs.integrator.method = IntegratorSettings::Method::rk4;
    rs.integrator.step = 0.01;
    const Vec x0 = avg.initial_state(s.initial, s.environment);
    t0 = std::chrono::steady_clock::now();
    const RunResult r2 = simulate(avg, s.environment, x0, s.u0, s.controllers, rs);
    const double w2 = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("| %s | %.0f | %.2f | %.0f | %.2f | %.0f |%s\n", s.name.c_str(), r1.t_final, w1, r1.t_final / w1, w2,
                r2.t_final / w2, (r1.stop_reason.empty() && r2.stop_reason.empty()) ? "" : " (stopped early)");
  }
  return 0;
}
