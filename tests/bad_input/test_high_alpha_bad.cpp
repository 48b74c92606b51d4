// Bad vehicle/study input for the high-alpha model is rejected with a precise message.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fdyn/io/errors.hpp"
#include "fdyn/models/high_alpha/high_alpha.hpp"
#include "../support/test_util.hpp"
#include "fdyn/models/registry.hpp"

namespace fdyn {
namespace {

std::string base() {
  return "type: high_alpha_longitudinal\nname: t\nmass: 20000\ninertia_z: 3e5\nwing_area: 62\nmac: 4.6\n"
         "static_aero:\n  phi1: -30\n  phi2: -15\n"
         "  Cx: {x: [-10, 90], y: [0.02, 0.0]}\n  Cy_phi1: {x: [-10, 90], y: [-0.8, 1.6]}\n"
         "  Cy_phi2: {x: [-10, 90], y: [-0.7, 1.7]}\n  mz_phi1: {x: [-10, 90], y: [0.3, 0.1]}\n"
         "  mz_phi2: {x: [-10, 90], y: [0.1, -0.1]}\n"
         "separation: {tau1: 0.13, tau2: 0.1, Kx: 1.0, alpha_x: 50}\n";
}

std::string load_error(const std::string& text) {
  // A folder of this process's own: ctest runs the tests of this file in parallel processes.
  static const test::TempDir dir;
  const auto p = dir.write("fdyn_ha_bad.yaml", text);
  try {
    load_vehicle(p);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(HighAlphaBadInput, ValidFileLoads) { EXPECT_EQ(load_error(base()), ""); }

TEST(HighAlphaBadInput, UnknownFieldHasHint) {
  EXPECT_NE(load_error(base() + "inertia_zz: 4\n").find("inertia_z"), std::string::npos);
}

TEST(HighAlphaBadInput, TableMustCoverMinus10To90) {
  std::string t = base();
  t.replace(t.find("Cx: {x: [-10, 90]"), 17, "Cx: {x: [-10, 60]");
  EXPECT_NE(load_error(t).find("90 deg"), std::string::npos);
}

TEST(HighAlphaBadInput, EqualStabilizerAnglesRejected) {
  std::string t = base();
  t.replace(t.find("phi2: -15"), 9, "phi2: -30");
  EXPECT_NE(load_error(t).find("phi2"), std::string::npos);
}

TEST(HighAlphaBadInput, NegativeTauRejected) {
  std::string t = base();
  t.replace(t.find("tau1: 0.13"), 10, "tau1: -0.1");
  EXPECT_NE(load_error(t).find("tau1"), std::string::npos);
}

}  // namespace
}  // namespace fdyn
