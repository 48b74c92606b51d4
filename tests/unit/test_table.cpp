// Unit tests of lookup tables (math/table.hpp).
#include <gtest/gtest.h>

#include "fdyn/math/table.hpp"
#include "fdyn/io/table_reader.hpp"
#include "../support/test_util.hpp"

using namespace fdyn;

TEST(Table, Interpolates1DAndClamps) {
  const Table1D t({0, 1, 3}, {0, 10, 30});
  EXPECT_DOUBLE_EQ(t(0.5), 5.0);
  EXPECT_DOUBLE_EQ(t(2.0), 20.0);
  EXPECT_DOUBLE_EQ(t(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(t(5.0), 30.0);
  EXPECT_DOUBLE_EQ(t.slope(2.0), 10.0);
}

TEST(Table, RejectsBadBreakpoints) {
  EXPECT_THROW(Table1D({0, 0}, {1, 2}), std::invalid_argument);
  EXPECT_THROW(Table1D({0, 2, 1}, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(Table1D({0}, {1}), std::invalid_argument);
  EXPECT_THROW(Table1D({0, 1}, {1}), std::invalid_argument);
}

TEST(Table, Bilinear2D) {
  const Table2D t({0, 1}, {0, 2}, {0, 2, 10, 12});  // z = 10 x + y
  EXPECT_DOUBLE_EQ(t(0.5, 1.0), 6.0);
  EXPECT_DOUBLE_EQ(t(1.0, 2.0), 12.0);
}

TEST(Table, ReadsFormsFromFiles) {
  test::TempDir d;
  d.write("t.csv", "alpha_deg,value\n0,1\n10,2\n20,4\n");
  const auto f = d.write("x.yaml",
                         "a: {x: [0, 10], y: [1, 2]}\n"
                         "b: [[0, 1], [10, 2]]\n"
                         "c: {csv: t.csv, x_column: alpha_deg, y_column: value}\n"
                         "bad: {x: [0, 10, 5], y: [1, 2, 3]}\n");
  const auto root = ConfigNode::load_file(f);
  EXPECT_NEAR(read_table1d(root["a"], Dim::angle, Dim::none)(deg2rad(5)), 1.5, 1e-12);
  EXPECT_NEAR(read_table1d(root["b"], Dim::angle, Dim::none)(deg2rad(5)), 1.5, 1e-12);
  EXPECT_NEAR(read_table1d(root["c"], Dim::angle, Dim::none)(deg2rad(15)), 3.0, 1e-12);
  try {
    read_table1d(root["bad"], Dim::none, Dim::none);
    FAIL() << "non-increasing breakpoints accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("strictly increasing"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad"), std::string::npos) << e.what();
  }
}
