// DAVE-ML reader: every checkData static check case embedded in the shipped NESC model files
// (data/nesc/models/) must reproduce the file's expected outputs within the file's own
// tolerance (<tol>), and malformed files give InputError naming file, line and element.
#include <gtest/gtest.h>

#include "fdyn/io/daveml.hpp"
#include "fdyn/io/errors.hpp"
#include "../support/test_util.hpp"

namespace fdyn {
namespace {

class DavemlCheckData : public ::testing::TestWithParam<const char*> {};

TEST_P(DavemlCheckData, AllStaticShotsPassToTheFileTolerance) {
  const DavemlModel m = DavemlModel::load(test::source_path(std::string("data/nesc/models/") + GetParam()));
  for (const auto& c : m.check_cases()) {
    std::string worst;
    EXPECT_LE(m.run_check(c, &worst), 0.0) << GetParam() << ": " << worst;
    EXPECT_FALSE(c.outputs.empty()) << c.name;
  }
}

INSTANTIATE_TEST_SUITE_P(Nesc, DavemlCheckData,
                         ::testing::Values("brick_aero.dml", "brick_inertia.dml", "cannonball_aero.dml",
                                           "cannonball_inertia.dml", "F16_package/F16_aero.dml",
                                           "F16_package/F16_prop.dml", "F16_package/F16_inertia.dml",
                                           "F16_package/F16_control.dml", "F16_package/F16_gnc.dml"));

TEST(Daveml, F16AeroHasCheckCases) {
  const DavemlModel m = DavemlModel::load(test::source_path("data/nesc/models/F16_package/F16_aero.dml"));
  EXPECT_GE(m.check_cases().size(), 10u);
}

TEST(Daveml, CalculationsTablesAndPiecewise) {
  const std::string xml = R"(<?xml version="1.0"?>
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML">
  <variableDef name="x" varID="X" units="nd"><isInput/></variableDef>
  <variableDef name="k" varID="K" units="nd" initialValue="3"/>
  <variableDef name="y" varID="Y" units="nd">
    <calculation><math xmlns="http://www.w3.org/1998/Math/MathML">
      <piecewise>
        <piece><apply><times/><ci>K</ci><ci>X</ci></apply><apply><lt/><ci>X</ci><cn>0</cn></apply></piece>
        <otherwise><apply><power/><ci>X</ci><cn>2</cn></apply></otherwise>
      </piecewise></math></calculation>
  </variableDef>
  <variableDef name="t" varID="T" units="nd"/>
  <breakpointDef bpID="B1"><bpVals>0, 1, 2</bpVals></breakpointDef>
  <breakpointDef bpID="B2"><bpVals>0, 10</bpVals></breakpointDef>
  <function name="f">
    <independentVarRef varID="X"/><independentVarRef varID="K"/><dependentVarRef varID="T"/>
    <functionDefn><griddedTableDef><breakpointRefs><bpRef bpID="B1"/><bpRef bpID="B2"/></breakpointRefs>
      <dataTable>0 100, 1 101, 4 104</dataTable></griddedTableDef></functionDefn>
  </function>
</DAVEfunc>)";
  const DavemlModel m = DavemlModel::parse(xml, "inline.dml");
  const int X = m.find("X"), Y = m.find("Y"), T = m.find("T");
  auto v = m.evaluate({{X, -2.0}});
  EXPECT_DOUBLE_EQ(v[static_cast<std::size_t>(Y)], -6.0);
  v = m.evaluate({{X, 1.5}});
  EXPECT_DOUBLE_EQ(v[static_cast<std::size_t>(Y)], 2.25);
  // Bilinear: at x = 1.5, k = 3: rows 1 and 4 -> 2.5 at k = 0, 102.5 at k = 10 -> 2.5 + 30 = 32.5.
  EXPECT_NEAR(v[static_cast<std::size_t>(T)], 32.5, 1e-12);
  v = m.evaluate({{X, 5.0}});  // beyond the breakpoints: end value held
  EXPECT_NEAR(v[static_cast<std::size_t>(T)], 4.0 + 30.0, 1e-12);
}

TEST(Daveml, BadFilesNameFileLineAndElement) {
  auto message = [](const std::string& xml) {
    try {
      DavemlModel::parse(xml, "bad.dml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string head = "<?xml version=\"1.0\"?>\n<DAVEfunc>\n";
  std::string m = message(head + "  <variableDef varID=\"A\">\n<calculation><math><apply><foo/><cn>1</cn></apply></math></calculation></variableDef>\n</DAVEfunc>");
  EXPECT_NE(m.find("bad.dml:4: element <foo>"), std::string::npos) << m;
  m = message(head + "<variableDef varID=\"A\"><calculation><math><ci>B</ci></math></calculation></variableDef>\n</DAVEfunc>");
  EXPECT_NE(m.find("element <ci>"), std::string::npos) << m;
  EXPECT_NE(m.find("no 'B'"), std::string::npos) << m;
  m = message(head + "<breakpointDef bpID=\"B\"><bpVals>1, 0</bpVals></breakpointDef></DAVEfunc>");
  EXPECT_NE(m.find("bpVals"), std::string::npos) << m;
  m = message(head + "<variableDef varID=\"A\"></DAVEfunc>");
  EXPECT_NE(m.find("not well-formed"), std::string::npos) << m;
  m = message(head + "<variableDef varID=\"A\"><calculation><math><ci>A</ci></math></calculation></variableDef></DAVEfunc>");
  EXPECT_NE(m.find("cycle"), std::string::npos) << m;
}

}  // namespace
}  // namespace fdyn
