// Tiltrotor benchmark (paper-000 aircraft, data/vehicles/tiltrotor_paper000.yaml): time per
// derivative evaluation and real-time factor of free flight from the hover trim, per rotor
// fidelity and step policy. Individual blades: RK4 5 ms, the scenarios' policy (2 steps per 10 ms
// controller period, 15.7 steps per revolution at 80 rad/s; accuracy: bench_tiltrotor_steps and the
// step-convergence test of the autopilot cases), and RK4 at 36 steps per revolution (2.18 ms, the
// fine reference); revolution average: RK4 at 10 ms. Target: >= 255x real time with
// individual blades.
#include "fdyn/build_info.hpp"
#include <benchmark/benchmark.h>

#include "fdyn/sim/runner.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"

using namespace fdyn;

namespace {
const std::filesystem::path kFile = std::filesystem::path(FDYN_SOURCE_DIR) / "data/vehicles/tiltrotor_paper000.yaml";

struct Setup {
  std::unique_ptr<TiltrotorVehicle> v;
  Environment env;
  Vec x0, u0;
  double step = 0.0;
  explicit Setup(LoadForm form) {
    const TiltrotorParams p = read_tiltrotor_params(ConfigNode::load_file(kFile));
    // Trim with the revolution-average rotors, then start the chosen fidelity from it.
    const TiltrotorVehicle avg(with_load_form(p, LoadForm::revolution_average));
    const TiltrotorTrimResult tr = trim_tiltrotor(avg, env, TiltrotorTrimSpec{});
    v = std::make_unique<TiltrotorVehicle>(with_load_form(p, form));
    InitialCondition ic;
    ic.attitude = RigidBodyState::from(tr.x.data()).euler();
    ic.extra.push_back({"delta_nacelle", 0.5 * kPi});
    x0 = v->initial_state(ic, env);
    u0 = tr.u;
    const double Omega = p.speed_schedule(0.5 * kPi);
    step = form == LoadForm::individual_blades ? kScenarioStep : kAverageStep;
    fine_step = 2.0 * kPi / Omega / kFineStepsPerRev;
  }
  double fine_step = 0.0;
  static constexpr double kScenarioStep = 0.005;  //!< [s] data/scenarios/tiltrotor_case*.yaml
  static constexpr double kAverageStep = 0.01;    //!< [s] revolution average
  static constexpr double kFineStepsPerRev = 36.0;
};
const Setup& setup(int form) {
  static const Setup blades(LoadForm::individual_blades), average(LoadForm::revolution_average);
  return form == 1 ? average : blades;
}
const char* kForms[] = {"individual_blades RK4 5 ms", "revolution_average RK4 10 ms", "individual_blades RK4 36 steps/rev"};
}  // namespace

static void BM_TiltrotorDerivative(benchmark::State& st) {
  const Setup& s = setup(static_cast<int>(st.range(0)));
  st.SetLabel(kForms[st.range(0)]);
  Vec xdot(s.x0.size());
  for (auto _ : st) {
    s.v->derivatives(0.0, s.x0, s.u0, s.env, xdot);
    benchmark::DoNotOptimize(xdot.data());
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_TiltrotorDerivative)->Arg(0)->Arg(1);

// 5 s of free flight; counter real_time_factor = simulated seconds per wall second.
static void BM_TiltrotorFreeFlight(benchmark::State& st) {
  const Setup& s = setup(static_cast<int>(st.range(0)));
  st.SetLabel(kForms[st.range(0)]);
  RunSettings rs;
  rs.duration = 5.0;
  rs.output_period = 0.05;
  rs.integrator.method = IntegratorSettings::Method::rk4;
  rs.integrator.step = st.range(0) == 2 ? s.fine_step : s.step;
  double sim = 0;
  for (auto _ : st) {
    const RunResult r = simulate(*s.v, s.env, s.x0, s.u0, {}, rs);
    benchmark::DoNotOptimize(r.x_final.data());
    sim += r.t_final;
  }
  st.counters["real_time_factor"] = benchmark::Counter(sim, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TiltrotorFreeFlight)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
