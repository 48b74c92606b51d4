// The HTML report writer: data layout, thinning, escaping, template handling. (That the page
// renders is checked in headless Chromium by tests/scripts/report.cmake.)
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "fdyn/output/report.hpp"

namespace fdyn {
namespace {

namespace fs = std::filesystem;

History ramp(std::size_t n) {
  History h;
  h.columns = {{"t", "s"}, {"V", "m/s"}, {"alpha", "deg"}};
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 0.1 * static_cast<double>(i), row[] = {t, 100.0 + t, 5.0};
    h.append(row);
  }
  return h;
}

TEST(Report, DataLayoutIsColumnMajorJson) {
  const History h = ramp(5);
  ReportOptions opt;
  opt.title = "a run";
  opt.analyses = {{"eigenvalues", {{{"label", "B"}, {"values", {{-1.0, 2.0}, {-1.0, -2.0}}}}}}};
  const auto j = nlohmann::json::parse(report_data_json({ReportRun{"r1", &h}}, {{"V_max", 100.4}}, opt));
  EXPECT_EQ(j["title"], "a run");
  ASSERT_EQ(j["runs"].size(), 1u);
  const auto& r = j["runs"][0];
  EXPECT_EQ(r["name"], "r1");
  EXPECT_EQ(r["columns"][1]["name"], "V");
  EXPECT_EQ(r["columns"][1]["unit"], "m/s");
  ASSERT_EQ(r["data"].size(), 3u);
  ASSERT_EQ(r["data"][0].size(), 5u);
  EXPECT_DOUBLE_EQ(r["data"][1][4].get<double>(), 100.4);
  EXPECT_DOUBLE_EQ(j["summary"]["V_max"].get<double>(), 100.4);
  EXPECT_DOUBLE_EQ(j["analyses"]["eigenvalues"][0]["values"][0][1].get<double>(), 2.0);
}

TEST(Report, LongHistoriesAreThinnedKeepingEnds) {
  const History h = ramp(10001);
  ReportOptions opt;
  opt.max_points = 1000;
  const auto j = nlohmann::json::parse(report_data_json({ReportRun{"r", &h}}, nullptr, opt));
  const auto& t = j["runs"][0]["data"][0];
  EXPECT_LE(t.size(), 1001u);
  EXPECT_GE(t.size(), 900u);
  EXPECT_DOUBLE_EQ(t.front().get<double>(), 0.0);
  EXPECT_NEAR(t.back().get<double>(), 1000.0, 1e-9);
  EXPECT_EQ(j["runs"][0]["rows"], 10001);
}

TEST(Report, NonFiniteBecomesNullAndTagsAreEscaped) {
  History h = ramp(2);
  h.data[1] = std::numeric_limits<double>::quiet_NaN();
  h.data[2] = std::numeric_limits<double>::infinity();
  ReportOptions opt;
  opt.title = "</script><script>alert(1)</script> <!--";
  const std::string s = report_data_json({ReportRun{"<b>", &h}}, {{"note", "</script>"}}, opt);
  EXPECT_EQ(s.find('<'), std::string::npos);
  const auto j = nlohmann::json::parse(s);
  EXPECT_TRUE(j["runs"][0]["data"][1][0].is_null());
  EXPECT_TRUE(j["runs"][0]["data"][2][0].is_null());
  EXPECT_EQ(j["title"], opt.title);  // the same text after parsing
  EXPECT_EQ(j["runs"][0]["name"], "<b>");
}

TEST(Report, TemplateMarkerIsReplaced) {
  const fs::path dir = fs::temp_directory_path() / ("fdyn_report_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path tpl = dir / "tpl.html";
  std::ofstream(tpl) << "<html><script id=\"fdyn-data\" type=\"application/json\">__FDYN_REPORT_DATA__</script></html>";
  const History h = ramp(3);
  ReportOptions opt;
  opt.template_file = tpl;
  {
    OutputDir out(dir / "run");
    write_report(out, h, {{"ok", true}}, opt);
    out.commit();
  }
  std::ifstream in(dir / "run" / "report.html");
  const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(html.find("__FDYN_REPORT_DATA__"), std::string::npos);
  EXPECT_NE(html.find("\"runs\":[{\"name\""), std::string::npos);

  std::ofstream(tpl) << "<html>no marker</html>";
  OutputDir out2(dir / "run2");
  EXPECT_THROW(write_report(out2, h, {}, opt), std::runtime_error);
  fs::remove_all(dir);
}

TEST(Report, HistoryMustStartWithTime) {
  History h;
  h.columns = {{"V", "m/s"}};
  const double row[] = {1.0};
  h.append(row);
  EXPECT_THROW(report_data_json({ReportRun{"r", &h}}, {}, ReportOptions{}), std::invalid_argument);
}

}  // namespace
}  // namespace fdyn
