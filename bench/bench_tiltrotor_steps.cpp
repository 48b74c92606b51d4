// Integration-step policy of the individual-blade tiltrotor (paper-000 aircraft): RK4 at
// 72 (reference), 36, 24, 18, 12, 9 and 8 steps per revolution, RK5 at 12 and 8. For each flight condition (hover,
// 130 km/h in helicopter mode, 220 km/h in airplane mode; trimmed) the full vehicle flies freely for kRevolutions
// revolutions from the trim; over the last revolution the mean thrust, power and hub moments of
// both rotors are taken (loads evaluated at every step, i.e. the periodic signal sampled N times
// per revolution) and the blade flap angles at its end are compared with the RK4 72-steps reference.
// Acceptance (README.md): mean thrust, power, hub moments within 0.5 % (moments relative
// to thrust x radius, as they are near zero in trim), flapping within 0.1 deg.
// Also prints the CPU time and real-time factor of 5 s of free flight per step policy.
// A plain program (no Google Benchmark loop): build/bench/bench_tiltrotor_steps.
#include "fdyn/build_info.hpp"
#include <cstdio>
#include <ctime>

#include "fdyn/sim/integrator.hpp"
#include "fdyn/sim/runner.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"

using namespace fdyn;

namespace {
const std::filesystem::path kFile = std::filesystem::path(FDYN_SOURCE_DIR) / "data/vehicles/tiltrotor_paper000.yaml";
constexpr int kRevolutions = 12;      // free flight before the measured revolution (transient of the start)
constexpr double kKmh = 1.0 / 3.6;

struct Means {
  double thrust = 0, power = 0, mx = 0, mz = 0;  // both rotors: sum of thrusts, power; hub moments (shaft x, z)
  double beta[2][kRotorMaxBlades] = {};           // flap angles at the end [rad]
  double scale_moment = 1;                         // thrust x radius (for the moment error)
  double cpu = 0;                                  // [s] of the flight
};

//! A fixed-step method at a number of steps per revolution.
struct Policy {
  IntegratorSettings::Method method;
  int steps_per_rev;
};

Means fly(const TiltrotorVehicle& v, const Environment& env, const Vec& x0, const Vec& u, Policy pol) {
  const int steps_per_rev = pol.steps_per_rev;
  const double Omega = x0(tr::kOmega);
  const double h = 2.0 * kPi / Omega / steps_per_rev;
  IntegratorSettings is;
  is.method = pol.method;
  is.step = h;
  Integrator integ(is, static_cast<std::size_t>(x0.size()));
  const OdeFunction f = [&](double t, const Vec& x, Vec& dx) { v.derivatives(t, x, u, env, dx); };
  Vec x = x0;
  double t = 0;
  const std::clock_t c0 = std::clock();
  for (int k = 0; k < kRevolutions * steps_per_rev; ++k, t += h) integ.advance(f, t, t + h, x);
  Means m;
  const double R = v.params().rotor[0]->params().radius;
  for (int k = 0; k < steps_per_rev; ++k, t += h) {
    TiltrotorEval e;
    v.evaluate(t, x, u, env, e, nullptr);
    for (int i = 0; i < 2; ++i) {
      m.thrust += e.rotor[i].thrust / steps_per_rev;
      m.power += e.rotor[i].power / steps_per_rev;
      m.mx += e.rotor[i].moment_s.x() / steps_per_rev;
      m.mz += e.rotor[i].moment_s.z() / steps_per_rev;
    }
    integ.advance(f, t, t + h, x);
  }
  m.cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  m.scale_moment = m.thrust * R;
  const int n = v.rotor_state_size(), nb = v.params().rotor[0]->n_flap();
  for (int i = 0; i < 2; ++i)
    for (int b = 0; b < nb; ++b) m.beta[i][b] = x(tr::kRotorStart + i * n + b);
  return m;
}
}  // namespace

int main() {
  const TiltrotorParams p = read_tiltrotor_params(ConfigNode::load_file(kFile));
  const Environment env;
  const TiltrotorVehicle avg(with_load_form(p, LoadForm::revolution_average));
  const TiltrotorVehicle v(with_load_form(p, LoadForm::individual_blades));
  const int nb = p.rotor[0]->params().n_blades;
  struct Cond {
    const char* name;
    double speed, delta;
  } conds[] = {{"hover", 0.0, 0.5 * kPi}, {"130 km/h helicopter", 130.0 * kKmh, 0.5 * kPi},
               {"220 km/h airplane", 220.0 * kKmh, 0.0}};
  using M = IntegratorSettings::Method;
  const Policy policies[] = {{M::rk4, 72}, {M::rk4, 36}, {M::rk4, 24}, {M::rk4, 18}, {M::rk4, 12},
                             {M::rk4, 9},  {M::rk4, 8},  {M::rk5, 12}, {M::rk5, 8}};
  for (const Cond& c : conds) {
    TiltrotorTrimSpec s;
    s.airspeed = c.speed;
    s.delta = c.delta;
    const TiltrotorTrimResult trv = trim_tiltrotor(v, env, s);  // periodic individual-blade start
    std::printf("\n%s (trim: %s)\n", c.name, trv.message.c_str());
    std::printf("method  steps/rev  step[ms]  dT[%%]    dP[%%]    dMx[%%TR] dMz[%%TR] dbeta[deg]  RTF(%d revs)\n",
                kRevolutions + 1);
    Means ref;
    for (const Policy& pol : policies) {
      const int N = pol.steps_per_rev;
      const Means m = fly(v, env, trv.x, trv.u, pol);
      if (&pol == &policies[0]) ref = m;
      double db = 0;
      for (int i = 0; i < 2; ++i)
        for (int b = 0; b < nb; ++b) db = std::max(db, std::abs(m.beta[i][b] - ref.beta[i][b]));
      const double sim = (kRevolutions + 1) * 2.0 * kPi / trv.x(tr::kOmega);
      std::printf("%-6s  %9d  %8.3f  %7.4f  %7.4f  %7.4f  %7.4f  %9.5f   %6.0f\n", to_string(pol.method), N, 1e3 * 2.0 * kPi / trv.x(tr::kOmega) / N,
                  100.0 * (m.thrust / ref.thrust - 1.0), 100.0 * (m.power / ref.power - 1.0),
                  100.0 * (m.mx - ref.mx) / ref.scale_moment, 100.0 * (m.mz - ref.mz) / ref.scale_moment,
                  rad2deg(db), m.cpu > 0 ? sim / m.cpu : 0.0);
    }
  }
  // Real-time factor of the benchmark flight (5 s from the hover trim, 0.05 s outputs) per policy.
  const TiltrotorTrimResult tr = trim_tiltrotor(avg, env, TiltrotorTrimSpec{});
  InitialCondition ic;
  ic.attitude = RigidBodyState::from(tr.x.data()).euler();
  ic.extra.push_back({"delta_nacelle", 0.5 * kPi});
  const Vec x0 = v.initial_state(ic, env);
  std::printf("\n5 s free flight from the hover trim (bench_tiltrotor setup), CPU time\n");
  std::printf("method  steps/rev  evaluations  CPU[ms]  us/eval  real-time factor\n");
  for (const Policy& pol : policies) {
    const int N = pol.steps_per_rev;
    RunSettings rs;
    rs.duration = 5.0;
    rs.output_period = 0.05;
    rs.integrator.method = pol.method;
    rs.integrator.step = 2.0 * kPi / p.speed_schedule(0.5 * kPi) / N;
    double best = 1e9;
    RunResult r;
    for (int rep = 0; rep < 3; ++rep) {
      const std::clock_t c0 = std::clock();
      r = simulate(v, env, x0, tr.u, {}, rs);
      best = std::min(best, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    }
    std::printf("%-6s  %9d  %11ld  %7.1f  %7.2f  %8.0f\n", to_string(pol.method), N, static_cast<long>(r.stats.evaluations), 1e3 * best,
                1e6 * best / static_cast<double>(r.stats.evaluations), r.t_final / best);
  }
  return 0;
}
