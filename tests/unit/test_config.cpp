// Unit tests of the input reader (io/config.hpp): units, ranges, hints, line numbers; field paths (io/overrides.hpp).
#include <gtest/gtest.h>

#include "fdyn/io/config.hpp"
#include "fdyn/io/overrides.hpp"

using namespace fdyn;

namespace {
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Config, UnitsAndDefaults) {
  const auto n = ConfigNode::parse_string("a: 220 km/h\nb: 10\nc: 0.5 rad\nd: 1500 rpm\ne: 3 ft\n", "t.yaml");
  EXPECT_NEAR(n["a"].number(Dim::velocity), 220 / 3.6, 1e-12);
  EXPECT_NEAR(n["b"].number(Dim::angle), deg2rad(10), 1e-15);
  EXPECT_NEAR(n["c"].number(Dim::angle), 0.5, 1e-15);
  EXPECT_NEAR(n["d"].number(Dim::rotor_speed), 1500 * 2 * kPi / 60, 1e-12);
  EXPECT_NEAR(n["e"].number(Dim::length), 0.9144, 1e-12);
}

TEST(Config, RejectsUnknownUnitNamingFieldAndLine) {
  const auto n = ConfigNode::parse_string("x: 1\nspeed: 10 furlongs\n", "s.yaml");
  const std::string e = error_of([&] { n["speed"].number(Dim::velocity); });
  EXPECT_NE(e.find("s.yaml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("'speed'"), std::string::npos) << e;
  EXPECT_NE(e.find("furlongs"), std::string::npos) << e;
  EXPECT_NE(e.find("km/h"), std::string::npos) << e;
}

TEST(Config, RejectsNonFinite) {
  const auto n = ConfigNode::parse_string("a: .nan\nb: .inf\nc: nan\n", "n.yaml");
  for (const char* k : {"a", "b", "c"}) EXPECT_NE(error_of([&] { n[k].number(); }).find("finite"), std::string::npos);
}

TEST(Config, UnknownFieldHasHint) {
  const auto n = ConfigNode::parse_string("mas: 3\n", "h.yaml");
  const std::string e = error_of([&] { n.expect_keys({"mass", "inertia"}); });
  EXPECT_NE(e.find("unknown field 'mas'"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'mass'"), std::string::npos) << e;
}

TEST(Config, MissingAndWrongType) {
  const auto n = ConfigNode::parse_string("m:\n  a: [1, 2]\n  b: hello\n", "w.yaml");
  EXPECT_NE(error_of([&] { n["m"]["c"]; }).find("missing required field 'm.c'"), std::string::npos);
  EXPECT_NE(error_of([&] { n["m"]["a"].number(); }).find("expected a number"), std::string::npos);
  EXPECT_NE(error_of([&] { n["m"]["b"].number(); }).find("got 'hello'"), std::string::npos);
  EXPECT_NE(error_of([&] { n["m"]["a"].vec3(); }).find("exactly 3"), std::string::npos);
  EXPECT_NE(error_of([&] { n["m"]["b"].choice({"rk4", "dopri5"}); }).find("one of [rk4, dopri5]"), std::string::npos);
}

TEST(Config, Ranges) {
  const auto n = ConfigNode::parse_string("a: -3\nb: 95\n", "r.yaml");
  EXPECT_NE(error_of([&] { n["a"].positive(Dim::mass); }).find("positive"), std::string::npos);
  EXPECT_NE(error_of([&] { n["b"].in_range(0, deg2rad(90), Dim::angle); }).find("from 0 to 90 [deg]"), std::string::npos);
  EXPECT_EQ(n["b"].integer(0, 100), 95);
}

TEST(Config, EditDistance) {
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("", "abc"), 3u);
}

// Field paths (io/overrides.hpp): the dotted and the bracket form of a list index, both walkers.
TEST(FieldPath, SplitsDottedAndBracketForms) {
  const auto a = split_field_path("initial.position_g[1]"), b = split_field_path("metrics.0.limit.max");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[2].key, "1");
  EXPECT_TRUE(a[2].bracket);
  ASSERT_EQ(b.size(), 4u);
  EXPECT_EQ(b[1].key, "0");
  EXPECT_FALSE(b[1].bracket);
  for (const char* bad : {"", ".", "a.", ".a", "a..b", "a[", "a[]", "a[1]b", "[", "a[1"})
    EXPECT_TRUE(split_field_path(bad).empty()) << "'" << bad << "'";
  EXPECT_EQ(split_field_path("a[1][2]").size(), 3u);
}

TEST(FieldPath, FindsExistingFieldsOnly) {
  const auto n = ConfigNode::parse_string("a: {b: [10, {c: 3}]}\nv: 1\n", "t.yaml");
  EXPECT_EQ(find_field(n, "a.b[0]")->raw().Scalar(), "10");
  EXPECT_EQ(find_field(n, "a.b.0")->raw().Scalar(), "10");
  EXPECT_EQ(find_field(n, "a.b[1].c")->raw().Scalar(), "3");
  EXPECT_EQ(find_field(n, "a.b.1.c")->raw().Scalar(), "3");
  for (const char* missing : {"a.x", "a.b[2]", "a.b.2", "a.b[-1]", "a.b.x", "v.w", "a[0]", "a.b[1].c.d", "a..b"})
    EXPECT_FALSE(find_field(n, missing).has_value()) << missing;
}

TEST(FieldPath, OverridesWithEitherIndexForm) {
  const auto n = ConfigNode::parse_string("a: {b: [10, 20]}\n", "t.yaml");
  apply_override(n, "a.b[1]", YAML::Node(21));
  apply_override(n, "a.b.0", YAML::Node(11));
  apply_override(n, "a.new.deep", YAML::Node(5));  // mappings on the way are created
  EXPECT_EQ(find_field(n, "a.b[0]")->raw().Scalar(), "11");
  EXPECT_EQ(find_field(n, "a.b[1]")->raw().Scalar(), "21");
  EXPECT_EQ(find_field(n, "a.new.deep")->raw().Scalar(), "5");
  EXPECT_NE(error_of([&] { apply_override(n, "a.b[2]", YAML::Node(1)); }).find("is a list of 2 items"), std::string::npos);
  EXPECT_NE(error_of([&] { apply_override(n, "a[0]", YAML::Node(1)); }).find("is not a list"), std::string::npos);
  EXPECT_NE(error_of([&] { apply_override(n, "a..b", YAML::Node(1)); }).find("is not a dotted field path"), std::string::npos);
}
