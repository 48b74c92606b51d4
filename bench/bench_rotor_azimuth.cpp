//! Azimuth stations of the revolution-average rotor: accuracy and cost per station count.
//!
//! The shipped paper-000 rotor (its own inflow), revolution-average load form, steady solutions
//! (solve_steady: Newton on the harmonic flapping and inflow states) in hover, at mu = 0.15 and at
//! mu = 0.30 (collective 10 deg, shaft 4 deg forward at speed), for each number of azimuth stations
//! against 72 stations: thrust and power [%], the flap harmonics a0, a1, b1 [deg], and the CPU time
//! of one rotor evaluation. The trapezoid rule over a revolution is exact for harmonics below the
//! station count, so the error falls quickly once the stations resolve the loads' harmonics. Prints
//! a table (bench/results/rotor_azimuth.txt, shown in docs/rotor.md).
#include "fdyn/build_info.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "fdyn/math/rotation.hpp"
#include "fdyn/rotor/rotor.hpp"

using namespace fdyn;

namespace {
struct Point {
  const char* name;
  double mu, shaft_deg;
};

// CPU time of one evaluation [us], best of 5 batches of 2000 (steady clock, the machine is shared).
double eval_us(const RotorModel& m, const RotorInput& in0, const RotorState& x) {
  RotorInput in = in0;
  RotorState d;
  RotorLoads L;
  double best = 1e30;
  volatile double sink = 0.0;
  for (int b = 0; b < 5; ++b) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < 2000; ++i) {
      in.azimuth = 0.01 * i;
      m.evaluate(x, in, d, L);
      sink = sink + L.thrust;
    }
    const double us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / 2000;
    best = std::min(best, us);
  }
  return best;
}
}  // namespace

int main() {
  const RotorModel ship = RotorModel::load(std::string(FDYN_SOURCE_DIR) + "/data/rotors/paper000_rotor.yaml");
  const Point points[] = {{"hover", 0.0, 0.0}, {"mu 0.15", 0.15, 4.0}, {"mu 0.30", 0.30, 4.0}};
  const int stations[] = {72, 36, 24, 16, 12, 8, 6};
  std::printf("revolution-average rotor (%s), collective 10 deg, steady solutions against 72 azimuth stations\n",
              ship.params().name.c_str());
  for (const Point& p : points) {
    std::printf("\n%s\nstations  dT[%%]      dP[%%]      da0[deg]   da1[deg]   db1[deg]   us/evaluation\n", p.name);
    RotorLoads ref{};
    for (int n : stations) {
      RotorOptions o = ship.params().options;
      o.load_form = LoadForm::revolution_average;
      o.n_azimuth = n;
      const RotorModel m = ship.with_options(o);
      RotorInput in;
      in.omega = m.params().omega_nominal;
      in.density = 1.225;
      in.collective = deg2rad(10.0);
      in.specific_force_s = Vec3(0.0, kStandardGravity, 0.0);
      const double V = p.mu * in.omega * m.params().radius, al = deg2rad(p.shaft_deg);
      in.v_air_s = Vec3(V, V * std::tan(al), 0.0);
      const RotorSteadyResult r = solve_steady(m, in);
      if (n == stations[0]) ref = r.loads;
      const RotorLoads& L = r.loads;
      std::printf("%8d  %9.5f  %9.5f  %9.5f  %9.5f  %9.5f  %8.2f\n", n, 100.0 * (L.thrust / ref.thrust - 1.0),
                  100.0 * (L.power / ref.power - 1.0), rad2deg(L.a0 - ref.a0), rad2deg(L.a1 - ref.a1),
                  rad2deg(L.b1 - ref.b1), eval_us(m, in, r.state));
    }
  }
  return 0;
}
