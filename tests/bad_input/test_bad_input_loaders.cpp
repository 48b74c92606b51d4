// Bad input, one case per class and per loader: vehicle files of each type, rotor,
// airfoil table, scenario, control system and study. Each starts from a shipped, valid file (the
// whole data/ tree is copied to a temporary folder so relative references keep working), breaks
// it in one way, and expects one InputError naming the file and the field.
#include <gtest/gtest.h>

#include <ostream>

#include <fstream>
#include <functional>
#include <regex>
#include <sstream>

#include "../support/test_util.hpp"
#include "fdyn/aero/airfoil.hpp"
#include "fdyn/control/block_diagram.hpp"
#include "fdyn/rotor/rotor.hpp"
#include "fdyn/sim/scenario.hpp"
#include "fdyn/sim/study.hpp"
#include "fdyn/vehicle/vehicle.hpp"
#include "fdyn/models/registry.hpp"

using namespace fdyn;
namespace fs = std::filesystem;

namespace {

struct LoaderCase {
  const char* name;
  const char* file;            // relative to data/
  const char* positive_field;  // a required positive number: "key" (first line "key: value")
  const char* required_line;   // a required single-line field whose line is removed
  const char* ref_field;       // a field naming another file ("" if none)
  std::function<void(const fs::path&)> load;
  const char* missing_msg = "missing required field";  // how this loader words a missing field
};
//! gtest prints the parameter by name (not as a byte dump) in test logs.
void PrintTo(const LoaderCase& c, std::ostream* os) { *os << c.name; }


std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Replaces the value of the first "<indent>key: value" line (comments kept out).
std::string set_value(const std::string& text, const std::string& key, const std::string& value) {
  const std::regex re("(^|\\n)([ ]*" + key + ":)[ ]*[^#\\n]*");
  std::smatch m;
  if (!std::regex_search(text, m, re)) throw std::logic_error("test setup: no field " + key);
  return text.substr(0, static_cast<std::size_t>(m.position(0))) + m[1].str() + m[2].str() + " " + value + " " +
         text.substr(static_cast<std::size_t>(m.position(0) + m.length(0)));
}
std::string drop_line(const std::string& text, const std::string& key) {
  const std::regex re("(^|\\n)[ ]*" + key + ":[^\\n]*");
  std::smatch m;
  if (!std::regex_search(text, m, re)) throw std::logic_error("test setup: no field " + key);
  return text.substr(0, static_cast<std::size_t>(m.position(0))) + m[1].str() +
         text.substr(static_cast<std::size_t>(m.position(0) + m.length(0)));
}

class LoaderBadInput : public ::testing::TestWithParam<LoaderCase> {
 protected:
  void SetUp() override { fs::copy(test::source_path("data"), dir_.path() / "data", fs::copy_options::recursive); }
  fs::path target() const { return dir_.path() / "data" / GetParam().file; }
  // Writes `text` over the target and expects an InputError containing every `needle`.
  void expect_error(const std::string& what, const std::string& text, std::vector<std::string> needles) {
    {
      std::ofstream(target(), std::ios::trunc) << text;
    }
    needles.push_back(fs::path(GetParam().file).filename().string());
    for (auto& n : needles) n.erase(0, n.find_first_not_of(' '));  // "  mass" (a nested key) -> "mass"
    try {
      GetParam().load(target());
      ADD_FAILURE() << GetParam().name << " / " << what << ": accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      for (const auto& n : needles)
        EXPECT_NE(m.find(n), std::string::npos) << GetParam().name << " / " << what << ": expected '" << n << "' in: " << m;
    } catch (const std::exception& e) {
      ADD_FAILURE() << GetParam().name << " / " << what << ": wrong exception type: " << e.what();
    }
  }
  test::TempDir dir_;
};

TEST_P(LoaderBadInput, EveryClassGivesOneClearError) {
  const LoaderCase& c = GetParam();
  const std::string good = slurp(target());
  ASSERT_NO_THROW(c.load(target())) << c.name << ": the shipped file must load";
  expect_error("empty", "\n", {"empty"});
  expect_error("not yaml", "key: [unclosed\nother: {", {"not valid YAML/JSON"});
  expect_error("top level list", "- 1\n- 2\n", {"top level must be a mapping"});
  expect_error("unknown field", good + "\nbogus_fieldx: 1\n", {"unknown field", "bogus_fieldx"});
  expect_error("missing field", drop_line(good, c.required_line), {c.missing_msg, c.required_line});
  expect_error("wrong type", set_value(good, c.positive_field, "[1, 2]"), {c.positive_field, "expected"});
  expect_error("unknown unit", set_value(good, c.positive_field, "3 parsecs"), {c.positive_field, "unknown unit 'parsecs'"});
  expect_error("non-finite", set_value(good, c.positive_field, ".nan"), {c.positive_field, "finite"});
  expect_error("out of range", set_value(good, c.positive_field, "-5"), {c.positive_field, "expected"});
  if (*c.ref_field) expect_error("missing reference", set_value(good, c.ref_field, "missing_ref.yaml"), {c.ref_field, "missing_ref.yaml"});
  fs::remove(target());
  expect_error("missing file", "", {});
}

// The missing-file case rewrites the target: handled by removing it after writing.
// The controller example drives the tiltrotor's elevator.
const VehiclePtr& tiltrotor() {
  static const VehiclePtr v = load_vehicle(test::source_path("data/vehicles/tiltrotor_paper000.yaml"));
  return v;
}

INSTANTIATE_TEST_SUITE_P(
    Loaders, LoaderBadInput,
    ::testing::Values(
        LoaderCase{"rigid_body vehicle", "vehicles/sphere.yaml", "mass", "mass", "", [](const fs::path& p) { load_vehicle(p); }},
        LoaderCase{"high_alpha vehicle", "vehicles/su27_high_alpha.yaml", "mass", "wing_area", "", [](const fs::path& p) { load_vehicle(p); }},
        LoaderCase{"tiltrotor vehicle", "vehicles/tiltrotor_paper000.yaml", "  mass", "hub_from_pivot", "file",
                   [](const fs::path& p) { load_vehicle(p); }},
        LoaderCase{"rotor", "rotors/paper000_rotor.yaml", "radius", "blades", "airfoil", [](const fs::path& p) { RotorModel::load(p); }},
        LoaderCase{"scenario", "scenarios/sphere_drop.yaml", "duration", "duration", "vehicle", [](const fs::path& p) { load_scenario(p); }},
        LoaderCase{"airfoil", "airfoils/paper_linear.yaml", "lift_slope", "stall_angle", "", [](const fs::path& p) { load_airfoil(p); }},
        LoaderCase{"study", "studies/high_alpha.yaml", "duration", "vehicle", "vehicle",
                   [](const fs::path& p) {
                     const ConfigNode root = ConfigNode::load_file(p);
                     const std::string type = root["study"].string();
                     OutputDir out(p.parent_path() / "study_out");  // never committed: temporaries only
                     if (const StudyType* st = model_registry().find_study(type)) st->run(root, out, StudyContext{true});
                   }},
        LoaderCase{"control system", "controllers/example_pitch_hold.yaml", "rate", "rate", "",
                   [](const fs::path& p) { load_block_diagram_file(p, *tiltrotor()); }, "expected exactly one of"}),
    [](const auto& info) {
      std::string n = info.param.name;
      for (auto& ch : n) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
      return n;
    });

}  // namespace
