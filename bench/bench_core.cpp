// Core engine benchmark: the generic rigid body with tabulated aerodynamics (F-16, NASA TP-1538
// tables), RK4 at 1 kHz. Reports the time per derivative evaluation and the real-time factor.
#include "fdyn/build_info.hpp"
#include <benchmark/benchmark.h>

#include "fdyn/sim/runner.hpp"
#include "fdyn/vehicle/vehicle.hpp"
#include "fdyn/models/registry.hpp"

using namespace fdyn;

namespace {
struct Setup {
  VehiclePtr v = load_vehicle(std::filesystem::path(FDYN_SOURCE_DIR) / "data/vehicles/f16_tabulated.yaml");
  Environment env;
  Vec x0, u0;
  Setup() {
    InitialCondition ic;
    ic.position_g = Vec3(0, 3000, 0);
    ic.airspeed = 150.0;
    ic.alpha = deg2rad(4.0);
    ic.attitude.theta = deg2rad(4.0);
    x0 = v->initial_state(ic, env);
    u0 = v->default_input();
    u0[0] = 20000;
    u0[1] = deg2rad(-2.0);
  }
};
const Setup& setup() {
  static const Setup s;
  return s;
}
}  // namespace

static void BM_RigidBodyDerivative(benchmark::State& st) {
  const Setup& s = setup();
  Vec xdot(s.x0.size());
  for (auto _ : st) {
    s.v->derivatives(0.0, s.x0, s.u0, s.env, xdot);
    benchmark::DoNotOptimize(xdot.data());
  }
  st.SetItemsProcessed(st.iterations());
}
BENCHMARK(BM_RigidBodyDerivative);

// 10 s of flight at RK4 1 kHz; counter "real_time_factor" = simulated seconds per wall second.
static void BM_RigidBodyRk4_1kHz(benchmark::State& st) {
  const Setup& s = setup();
  RunSettings rs;
  rs.duration = 10.0;
  rs.output_period = 0.02;
  rs.integrator.method = IntegratorSettings::Method::rk4;
  rs.integrator.step = 1e-3;
  double sim = 0;
  for (auto _ : st) {
    const RunResult r = simulate(*s.v, s.env, s.x0, s.u0, {}, rs);
    benchmark::DoNotOptimize(r.x_final.data());
    sim += rs.duration;
  }
  st.counters["real_time_factor"] = benchmark::Counter(sim, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RigidBodyRk4_1kHz)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
