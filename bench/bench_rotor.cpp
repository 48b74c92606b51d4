//! Rotor evaluation throughput: rotor evaluations/s and blade-element evaluations/s for each inflow
//! model and both load forms (shipped paper-000 rotor, NACA 23012 table, forward flight mu ~ 0.15).
//! Budget: a tiltrotor (2 rotors x 3 blades) >= 255x real time in individual-blade mode,
//! i.e. ~25 million blade-element evaluations per second on one core.
//! BM_RotorShipped: the shipped rotor file as it is (its inflow and load form), loads only (no hub
//! acceleration response); bench/vs_jsbsim.sh reads it as the rotors' share of one evaluation.
#include "fdyn/build_info.hpp"
#include <benchmark/benchmark.h>

#include "fdyn/rotor/rotor.hpp"

using namespace fdyn;

namespace {
const RotorModel& ship() {
  static const RotorModel m = RotorModel::load(std::string(FDYN_SOURCE_DIR) + "/data/rotors/paper000_rotor.yaml");
  return m;
}

void run_rotor(benchmark::State& st, const RotorModel& m) {
  const RotorOptions& o = m.params().options;
  RotorInput in;
  in.omega = m.params().omega_nominal;
  in.collective = deg2rad(10.0);
  in.specific_force_s = Vec3(0, kStandardGravity, 0);
  in.v_air_s = Vec3(30.0, 2.0, 1.0);
  in.omega_s = Vec3(0.05, 0.02, 0.1);
  RotorState x = m.initial_state(in), d;
  RotorLoads L;
  long elems = 0;
  double psi = 0.0;
  for (auto _ : st) {
    in.azimuth = psi;
    psi += 0.05;
    m.evaluate(x, in, d, L);
    benchmark::DoNotOptimize(d);
    benchmark::DoNotOptimize(L);
    elems += L.element_evaluations;
  }
  st.counters["rotor_evals/s"] = benchmark::Counter(static_cast<double>(st.iterations()), benchmark::Counter::kIsRate);
  st.counters["elements/s"] = benchmark::Counter(static_cast<double>(elems), benchmark::Counter::kIsRate);
  st.SetLabel(std::string(to_string(o.inflow)) + "/" + to_string(o.load_form));
}

void BM_RotorEvaluate(benchmark::State& st) {
  RotorOptions o = ship().params().options;
  o.inflow = static_cast<InflowModel>(st.range(0));
  o.load_form = static_cast<LoadForm>(st.range(1));
  run_rotor(st, ship().with_options(o));
}

void BM_RotorShipped(benchmark::State& st) { run_rotor(st, ship()); }
}  // namespace

BENCHMARK(BM_RotorEvaluate)->ArgsProduct({{0, 1, 2, 3}, {0, 1}});
BENCHMARK(BM_RotorShipped);
BENCHMARK_MAIN();
