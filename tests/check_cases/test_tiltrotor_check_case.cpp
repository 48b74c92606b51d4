// Regression check case for the tiltrotor vehicle (data/vehicles/tiltrotor_paper000.yaml):
// trims (hover, 130 km/h helicopter mode, 220 km/h airplane mode; revolution-average rotors),
// one individual-blade derivative evaluation at the benchmark's start state, and 5 s of
// individual-blade free flight from the hover trim (the setup of bench/bench_tiltrotor.cpp:
// RK4, 36 steps per revolution) are compared with stored reference output
// (tests/check_cases/tiltrotor_reference.json). It guards the speed optimisations of the vehicle
// (README.md, "Benchmark"): they must not change results. Physics is tested
// independently in tests/physics/test_tiltrotor.cpp.
// The reference: the exact refactors (fast angle wrap, reuse of the mounting pose, dJ/dt skipped at
// rest, ...) were checked bit-identical against the code before the optimisations. The stored file was
// then rewritten once after the wing's induced-angle solve became a
// converged secant iteration (the old fixed 5 chord iterations were not converged on the stalled,
// rotor-washed wing strips in hover): against the fixed iterations the hover trim power moved by 1.3e-7 relative and
// the controls by < 1e-5 deg, the 130/220 km/h trims by < 1e-10; after 5 s of free flight the pitch
// attitude differs by 5e-5 deg. Rewritten again after the intended model change
// of the rotor wake at the wing to the skewed cylinder from the disk plane (aero/loads.hpp
// RotorWash::disk_normal_b): the hover and 220 km/h airplane trims are unchanged (the wake there
// runs along the shaft), the 130 km/h helicopter trim power moved from 185.3 to 152.0 kW.
// Rewritten after the intended change to the full hub kinematics of eq. 3 (rotors see the body's
// angular acceleration and the hub's true specific force, coupling solved exactly): trims move by
// round-off of the near-zero accelerations (hover power 1.4e-7 relative, controls < 2e-8 rad), the
// 5 s free flight by 0.5 mm in height and 0.0016 deg in pitch. Rewritten after the intended change
// of the rotor file to the paper's inflow (Drees above mu ~ 0.15, Prandtl tip loss in axial flight)
// with induced_factor 1.08 calibrated to the XV-15 hover test: hover trim power 368.4 -> 421.6 kW,
// 130 km/h helicopter 152.0 -> 160.3 kW, 220 km/h airplane 158.8 -> 158.9 kW. Regenerate
// only after an intended model change: FDYN_WRITE_TILTROTOR_REF=<file> build/fdyn_tests
// --gtest_filter='TiltrotorCheckCase.*'.
// Tolerances: derivative 1e-9 relative to the largest |xdot| component of its group (exact
// refactors change only round-off, measured <= 1e-15); trims 1e-7 relative + 1e-8 absolute (the
// Newton solution is converged to a residual of 1e-8; round-off moves near-zero components such as
// the hover bank by ~1e-12); the 5 s history 1e-7 relative + 1e-6 absolute (round-off-level
// changes, e.g. the Taylor sin/cos of the induced angle, grow to ~1e-8 absolute over 5 s: the
// near-zero airspeed makes alpha/beta outputs of the hover sensitive).
#include "fdyn/build_info.hpp"
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fdyn/sim/runner.hpp"
#include "fdyn/models/tiltrotor/tiltrotor_trim.hpp"

using namespace fdyn;

namespace {
const std::filesystem::path kVehicleFile =
    std::filesystem::path(FDYN_SOURCE_DIR) / "data/vehicles/tiltrotor_paper000.yaml";
const std::filesystem::path kReference =
    std::filesystem::path(FDYN_SOURCE_DIR) / "tests/check_cases/tiltrotor_reference.json";
constexpr double kKmh = 1.0 / 3.6;

nlohmann::json vec_json(const Vec& v) {
  std::vector<double> a(v.data(), v.data() + v.size());
  return a;
}

struct Case {
  const char* name;
  double speed, delta;
};
const Case kTrims[] = {{"hover", 0.0, 0.5 * kPi}, {"helicopter_130kmh", 130.0 * kKmh, 0.5 * kPi},
                       {"airplane_220kmh", 220.0 * kKmh, 0.0}};

//! Computes every checked quantity (the same code writes and checks the reference).
nlohmann::json compute() {
  nlohmann::json out;
  const TiltrotorParams p = read_tiltrotor_params(ConfigNode::load_file(kVehicleFile));
  const Environment env;
  const TiltrotorVehicle avg(with_load_form(p, LoadForm::revolution_average));
  for (const Case& c : kTrims) {
    TiltrotorTrimSpec s;
    s.airspeed = c.speed;
    s.delta = c.delta;
    const TiltrotorTrimResult r = trim_tiltrotor(avg, env, s);
    out["trim"][c.name] = {{"x", vec_json(r.x)}, {"u", vec_json(r.u)}, {"power_W", r.power_required}};
  }
  // Benchmark setup: individual blades started from the hover trim.
  const TiltrotorTrimResult tr = trim_tiltrotor(avg, env, TiltrotorTrimSpec{});
  const TiltrotorVehicle v(with_load_form(p, LoadForm::individual_blades));
  InitialCondition ic;
  ic.attitude = RigidBodyState::from(tr.x.data()).euler();
  ic.extra.push_back({"delta_nacelle", 0.5 * kPi});
  const Vec x0 = v.initial_state(ic, env);
  Vec xdot(x0.size());
  v.derivatives(0.0, x0, tr.u, env, xdot);
  out["x0"] = vec_json(x0);
  out["xdot0"] = vec_json(xdot);
  RunSettings rs;
  rs.duration = 5.0;
  rs.output_period = 0.05;
  rs.integrator.method = IntegratorSettings::Method::rk4;
  rs.integrator.step = 2.0 * kPi / p.speed_schedule(0.5 * kPi) / 36.0;
  const RunResult run = simulate(v, env, x0, tr.u, {}, rs);
  out["x_final"] = vec_json(run.x_final);
  // Every output column at t = 1, 2, ..., 5 s.
  const History& h = run.history;
  const auto t = h.column("t");
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double tk = std::round(t[i]);
    if (std::abs(t[i] - tk) > 1e-9 || tk < 1.0) continue;
    nlohmann::json row;
    for (const auto& col : h.columns) row[col.name] = h.column(col.name)[i];
    out["history"].push_back(row);
  }
  return out;
}

//! Largest |a - b| / (abs + rel |b|) over two arrays (<= 1 passes).
double worst(const nlohmann::json& a, const nlohmann::json& b, double rel, double abs, double scale = 0.0) {
  double w = 0.0;
  EXPECT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    const double x = a[i].get<double>(), y = b[i].get<double>();
    w = std::max(w, std::abs(x - y) / (abs + rel * std::max(std::abs(y), scale)));
  }
  return w;
}
double max_abs(const nlohmann::json& a) {
  double m = 0.0;
  for (const auto& v : a) m = std::max(m, std::abs(v.get<double>()));
  return m;
}
}  // namespace

TEST(TiltrotorCheckCase, MatchesStoredReference) {
  const nlohmann::json now = compute();
  if (const char* w = std::getenv("FDYN_WRITE_TILTROTOR_REF")) {
    std::ofstream(w) << now.dump(1) << '\n';
    GTEST_SKIP() << "reference written to " << w;
  }
  std::ifstream in(kReference);
  ASSERT_TRUE(in) << kReference;
  const nlohmann::json ref = nlohmann::json::parse(in);
  for (const Case& c : kTrims) {
    const auto& a = now["trim"][c.name];
    const auto& b = ref["trim"][c.name];
    EXPECT_LE(worst(a["x"], b["x"], 1e-7, 1e-8), 1.0) << c.name << " trim state";
    EXPECT_LE(worst(a["u"], b["u"], 1e-7, 1e-8), 1.0) << c.name << " trim controls";
    EXPECT_NEAR(a["power_W"].get<double>(), b["power_W"].get<double>(), 1e-7 * b["power_W"].get<double>()) << c.name;
  }
  EXPECT_LE(worst(now["x0"], ref["x0"], 1e-9, 1e-12), 1.0) << "initial state";
  // Derivative groups: rigid body (13), nacelle/drive train/azimuth (5), rotors (rest).
  const auto& d = now["xdot0"];
  const auto& dr = ref["xdot0"];
  ASSERT_EQ(d.size(), dr.size());
  auto slice = [](const nlohmann::json& j, std::size_t a, std::size_t b) {
    return nlohmann::json(std::vector<double>(j.begin() + static_cast<long>(a), j.begin() + static_cast<long>(b)));
  };
  const std::size_t cuts[] = {0, 13, 18, d.size()};
  for (int g = 0; g < 3; ++g) {
    const auto A = slice(d, cuts[g], cuts[g + 1]), B = slice(dr, cuts[g], cuts[g + 1]);
    EXPECT_LE(worst(A, B, 1e-9, 1e-300, max_abs(B)), 1.0) << "derivative group " << g;
  }
  EXPECT_LE(worst(now["x_final"], ref["x_final"], 1e-7, 1e-6), 1.0) << "state after 5 s";
  // Measured deviation (relative, floor 1e-300) for the record.
  RecordProperty("xdot0_rigid_body_rel", std::to_string(worst(slice(d, 0, 13), slice(dr, 0, 13), 1.0, 1e-300, max_abs(slice(dr, 0, 13)))));
  RecordProperty("x_final_abs", std::to_string(worst(now["x_final"], ref["x_final"], 0.0, 1.0)));
  ASSERT_EQ(now["history"].size(), ref["history"].size());
  for (std::size_t k = 0; k < ref["history"].size(); ++k)
    for (const auto& [col, value] : ref["history"][k].items()) {
      const double a = now["history"][k][col].get<double>(), b = value.get<double>();
      EXPECT_LE(std::abs(a - b), 1e-6 + 1e-7 * std::abs(b)) << col << " at row " << k;
    }
}
