// Regression check case (tier 3) for the high-alpha study: the study as shipped is compared with
// stored reference output (tests/check_cases/high_alpha_reference.json, made by
// tools/make_high_alpha_check_case.py). Physics is checked independently in
// tests/physics/test_high_alpha.cpp; this catches unintended changes.
// Tolerances: trim/equilibrium states 1e-7 relative (they are solved to 1e-12); time histories
// 1e-4 relative + 1e-3 absolute — the alpha(0) = 6.5 deg run departs from the unstable point B
// (doubling time 1.9 s), so round-off differences between compilers grow by up to ~1e9 over 60 s;
// Cobra metrics 1e-3 relative.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/test_util.hpp"
#include "fdyn/output/output.hpp"

using namespace fdyn;

namespace {
nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
void expect_close(double a, double b, double rel, double abs, const std::string& what) {
  EXPECT_LE(std::abs(a - b), abs + rel * std::abs(b)) << what << ": " << a << " vs reference " << b;
}
void compare_history(const History& h, const nlohmann::json& ref, const std::string& name) {
  const auto t = h.column("t");
  const auto& rt = ref["t (s)"];
  for (const auto& [col, values] : ref.items()) {
    if (col == "t (s)") continue;
    const auto v = h.column(col);
    for (std::size_t k = 0; k < rt.size(); ++k) {
      const double tk = rt[k].get<double>();
      std::size_t i = 0;
      while (i < t.size() && std::abs(t[i] - tk) > 1e-9) ++i;
      ASSERT_LT(i, t.size()) << name << ": no row at t = " << tk;
      expect_close(v[i], values[k].get<double>(), 1e-4, 1e-3, name + " " + col + " at t = " + std::to_string(tk));
    }
  }
}
}  // namespace

TEST(CheckCaseHighAlpha, StudyMatchesStoredReference) {
  test::TempDir d;
  const auto out = d.path() / "ha";
  const auto r = test::run_fdyn("run '" + test::source_path("data/studies/high_alpha.yaml").string() + "' --out '" + out.string() + "' -q");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto ref = read_json(test::source_path("tests/check_cases/high_alpha_reference.json"));
  const auto sum = read_json(out / "summary.json");
  for (const char* p : {"B", "C"})
    for (const auto& [k, v] : ref[p].items()) expect_close(sum[p]["state"][k].get<double>(), v.get<double>(), 1e-7, 1e-9, std::string(p) + " " + k);
  for (const auto& [k, v] : ref["cobra"].items())
    expect_close(sum["fig06_cobra"][k].get<double>(), v.get<double>(), 1e-3, 1e-3, "cobra " + k);
  expect_close(sum["fig16_indicators"]["stable_from (s)"].get<double>(), ref["indicators_stable_from (s)"].get<double>(), 0, 0.051,
               "indicators stable from");
  compare_history(read_history_csv(out / "fig07_alpha0.csv"), ref["fig07_alpha0"], "fig07_alpha0");
  compare_history(read_history_csv(out / "fig06_cobra.csv"), ref["fig06_cobra"], "fig06_cobra");
}
