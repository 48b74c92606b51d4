//! Regression check cases for `fdyn rotor`: the shipped rotor's hover and forward-flight
//! sweeps are run through the CLI and compared with stored reference output (tests/check_cases/rotor_*.json,
//! written by the same commands; see tests/check_cases/rotor_check_cases.md to regenerate them after an
//! intended model change). These guard against unintended changes; they are not physics truth — the
//! physics tests (tests/physics/test_rotor_physics.cpp) compare with independent references.
//!
//! Tolerances: every number agrees to 1e-6 relative (far above floating-point reordering, ~1e-12, and
//! far below any modelling change of interest), with absolute floors for values that are near zero:
//! coefficients 1e-9, angles 1e-6 deg, forces and moments 1e-3 N / N m, power 1e-2 W. The point inputs
//! (mu, shaft angle, collective) and the header (rotor, inflow, load form, solidity) must match exactly.
#include "fdyn/build_info.hpp"
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <string>

#include "../support/test_util.hpp"

namespace {
using nlohmann::json;
using fdyn::test::TempDir;

constexpr double kRelTol = 1e-6;

double abs_floor(const std::string& key) {
  if (key.find("_deg") != std::string::npos) return 1e-6;
  if (key == "power_W") return 1e-2;
  if (key.find("_N") != std::string::npos) return 1e-3;  // _N, _Nm, _shaft_N, _shaft_Nm
  return 1e-9;                                            // CT, CQ, CP, FM, lambda, ...
}

void expect_close(const std::string& where, const std::string& key, const json& got, const json& ref) {
  if (ref.is_null()) {
    EXPECT_TRUE(got.is_null()) << where << " " << key;
    return;
  }
  if (ref.is_array()) {
    ASSERT_TRUE(got.is_array()) << where << " " << key;
    ASSERT_EQ(got.size(), ref.size()) << where << " " << key;
    for (std::size_t i = 0; i < ref.size(); ++i) expect_close(where, key + "[" + std::to_string(i) + "]", got[i], ref[i]);
    return;
  }
  ASSERT_TRUE(got.is_number()) << where << " " << key;
  const double g = got.get<double>(), r = ref.get<double>();
  EXPECT_NEAR(g, r, kRelTol * std::abs(r) + abs_floor(key)) << where << " " << key;
}

void check_case(const std::string& reference, const std::string& args) {
  const std::string src = FDYN_SOURCE_DIR;
  std::ifstream f(src + "/tests/check_cases/" + reference);
  ASSERT_TRUE(f) << reference;
  const json ref = json::parse(f);
  TempDir tmp;
  const auto out = tmp.path() / "out.json";
  const auto r = fdyn::test::run_fdyn("rotor data/rotors/paper000_rotor.yaml " + args + " --json '" + out.string() + "'", src);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream g(out);
  ASSERT_TRUE(g) << "no JSON written";
  const json got = json::parse(g);
  for (const char* k : {"rotor", "file", "inflow", "load_form", "blades"}) EXPECT_EQ(got[k], ref[k]) << reference << " " << k;
  for (const char* k : {"solidity", "omega_rad_s", "density_kg_m3", "radius_m"}) expect_close(reference, k, got[k], ref[k]);
  ASSERT_EQ(got["points"].size(), ref["points"].size()) << reference;
  for (std::size_t i = 0; i < ref["points"].size(); ++i) {
    const json& p = got["points"][i];
    const json& q = ref["points"][i];
    const std::string where = reference + " point " + std::to_string(i);
    for (const char* k : {"mu", "shaft_angle_deg", "collective_deg"}) ASSERT_EQ(p[k], q[k]) << where << " " << k;
    ASSERT_EQ(p.size(), q.size()) << where << ": different fields";
    for (auto it = q.begin(); it != q.end(); ++it) {
      ASSERT_TRUE(p.contains(it.key())) << where << " missing " << it.key();
      expect_close(where, it.key(), p[it.key()], it.value());
    }
  }
}
}  // namespace

// Hover collective sweep 0..14 deg, BEMT inflow with Prandtl tip loss, revolution average.
TEST(RotorCheckCases, HoverSweepBemt) {
  check_case("rotor_hover_bemt.json", "--inflow bemt --load-form revolution_average --collective 0 14 2");
}

// Forward flight mu 0.1..0.3 x shaft angle -5/0/+5 deg at 10 deg collective, uniform Glauert inflow,
// individual blades (the time-marched periodic solution).
// References of the uniform and Drees cases regenerated after the intended change of the rotor
// file's induced_factor from 1.0 to 1.08 (calibration to the XV-15 hover test; the default inflow
// became `paper`, so the uniform case now names its inflow); the BEMT case does not use the factor
// and is unchanged.
TEST(RotorCheckCases, ForwardFlightUniformIndividualBlades) {
  check_case("rotor_forward_uniform.json", "--inflow uniform --collective 10 --mu 0.1 0.3 0.1 --shaft-angle -5 5 5");
}

// Forward flight with the Drees inflow and the paper's revolution average (eqs. 14-15, 19-24).
TEST(RotorCheckCases, ForwardFlightDreesRevolutionAverage) {
  check_case("rotor_forward_drees_average.json",
             "--inflow drees --load-form revolution_average --collective 6 12 6 --mu 0.15 0.35 0.2 --shaft-angle 5");
}
