// The YAML section reader (yaml_reader.h): each kind of refusal names the source, the field's
// path, the value and what is allowed; defaults, units, scales, lists, one-section files, tables.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "auriga_common/units.h"
#include "auriga_common/yaml_reader.h"

namespace ac = auriga_common;
using ac::NumberSpec;
using ac::Range;
using ac::YamlSection;

namespace {

const std::string kSrc = "test.yaml";

YamlSection top(const std::string& text) {
  return YamlSection(ac::parseYamlText(text, kSrc, "test"), "", kSrc);
}

/// The message of the ConfigError that `f` throws ("" when it throws none).
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const ac::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReader, NumbersInRangeWithUnitsAndScale) {
  YamlSection s = top("a: 2.5\nb: 30\nc: 0\n");
  EXPECT_DOUBLE_EQ(s.number("a", 0.0, {"m", Range::leftOpen(0, 10)}), 2.5);
  EXPECT_DOUBLE_EQ(s.required("b", {"deg", Range::closed(-90, 90), ac::kDeg}), 30 * ac::kDeg);
  EXPECT_DOUBLE_EQ(s.number("c", 1.0, {"", Range::closed(0, 1)}), 0.0);
  // Absent: the default as given (in SI), not scaled.
  EXPECT_DOUBLE_EQ(s.number("d", 0.25, {"deg", Range::closed(-90, 90), ac::kDeg}), 0.25);
  EXPECT_NO_THROW(s.rejectUnknown());
}

TEST(YamlReader, RefusalsNameSourceFieldValueAndRange) {
  EXPECT_EQ(refusal([] {
              YamlSection s = top("tractor: {length: 0}");
              s.section("tractor").number("length", 1.0, {"m", Range::leftOpen(0, 50)});
            }),
            "test.yaml: 'tractor.length' = 0 is out of range: allowed (0, 50] m");
  EXPECT_EQ(refusal([] {
              top("x: .nan").number("x", 0, {"m", Range::closed(-1, 1)});
            }),
            "test.yaml: 'x' = nan is out of range: allowed [-1, 1] m");
  EXPECT_EQ(refusal([] {
              top("x: -.inf").number("x", 0, {"", Range::closed(0, 1)});
            }),
            "test.yaml: 'x' = -.inf is out of range: allowed [0, 1]");
  EXPECT_EQ(refusal([] {
              top("x: fast").number("x", 0, {"s", Range::closed(0, 1)});
            }),
            "test.yaml: 'x' = 'fast' is not a number (s)");
  EXPECT_EQ(refusal([] {
              top("x: [1, 2]").number("x", 0, {"s", Range::closed(0, 1)});
            }),
            "test.yaml: 'x' = '<non-scalar>' is not a number (s)");
  EXPECT_EQ(refusal([] {
              top("y: 1").required("x", {"m", Range::closed(0, 1)});
            }),
            "test.yaml: 'x' is required (m)");
  EXPECT_EQ(refusal([] { top("n: 2.5").integer("n", 1, 0, 10); }),
            "test.yaml: 'n' = 2.5 must be an integer");
  EXPECT_EQ(refusal([] { top("n: 11").integer("n", 1, 0, 10); }),
            "test.yaml: 'n' = 11 is out of range: allowed [0, 10] (integer)");
  EXPECT_EQ(refusal([] { top("b: maybe").flag("b", false); }),
            "test.yaml: 'b' must be true or false");
  EXPECT_EQ(refusal([] { top("t: {a: 1}").text("t", ""); }), "test.yaml: 't' must be a string");
  EXPECT_EQ(refusal([] {
              top("m: frozen").choice("m", "nan", {"stuck", "nan"});
            }),
            "test.yaml: 'm' = 'frozen' is not one of: stuck, nan");
  EXPECT_EQ(refusal([] { top("x: 1").requiredText("name"); }), "test.yaml: 'name' is required");
  EXPECT_EQ(refusal([] { top("x: 1").requiredSection("tractor"); }),
            "test.yaml: 'tractor' is required");
  EXPECT_EQ(refusal([] { top("tractor: oops").section("tractor"); }),
            "test.yaml: 'tractor' must be a mapping");
}

TEST(YamlReader, UnknownKeysAreRefusedNamingTheKnownOnes) {
  YamlSection s = top("speed: 1\nsped: 2\n");
  s.number("speed", 0, {"m/s", Range::closed(0, 5)});
  s.number("accel", 0, {"m/s^2", Range::closed(0, 5)});
  EXPECT_EQ(refusal([&] { s.rejectUnknown(); }),
            "test.yaml: 'sped' is not a known key (known here: accel, speed)");
  YamlSection t = top("body: {front: 1, frnot: 2}");
  YamlSection b = t.section("body");
  b.number("front", 0, {"m", Range::closed(-5, 5)});
  EXPECT_EQ(refusal([&] { b.rejectUnknown(); }),
            "test.yaml: 'body.frnot' is not a known key (known here: front)");
}

TEST(YamlReader, AListOrAMappingAsAKeyIsRefused) {
  EXPECT_EQ(refusal([] { top("? [1, 2]\n: 3\n").rejectUnknown(); }),
            "test.yaml: '(top level)' has a list or a mapping as a key, not a name");
  EXPECT_EQ(refusal([] { top("s: {? {a: 1} : 2}").section("s").keys(); }),
            "test.yaml: 's' has a list or a mapping as a key, not a name");
}

TEST(YamlReader, EmptyOrAbsentSectionsKeepTheDefaults) {
  YamlSection s = top("empty:\nx: 1\n");
  YamlSection e = s.section("empty");
  EXPECT_FALSE(e.exists());
  EXPECT_DOUBLE_EQ(e.number("k", 4.0, {"m", Range::closed(0, 5)}), 4.0);
  EXPECT_NO_THROW(e.rejectUnknown());
  YamlSection a = s.section("absent");
  EXPECT_FALSE(a.exists());
  EXPECT_EQ(a.key("k"), "absent.k");
  s.number("x", 0, {"", Range::closed(0, 2)});
  EXPECT_NO_THROW(s.rejectUnknown());
}

TEST(YamlReader, ListsAndTheirElements) {
  YamlSection s =
      top("angles: [10, -20]\n"
          "points: [[0, 1], [2, 3], [4]]\n"
          "items: [{a: 1}, oops]\n"
          "scalar: 3\n");
  const auto angles =
      s.list("angles", "a list in deg").numbers({"deg", Range::closed(-90, 90), ac::kDeg});
  ASSERT_EQ(angles.size(), 2u);
  EXPECT_DOUBLE_EQ(angles[1], -20 * ac::kDeg);
  const ac::YamlList pts = s.list("points", "a list of points", 1);
  EXPECT_EQ(pts.key(2), "points[2]");
  EXPECT_DOUBLE_EQ(pts.list(1, "a point [x, y] in m", 2, 2).number(0, {"m", Range::closed(-9, 9)}),
                   2.0);
  EXPECT_EQ(refusal([&] { pts.list(2, "a point [x, y] in m", 2, 2); }),
            "test.yaml: 'points[2]' must be a point [x, y] in m");
  EXPECT_EQ(refusal([&] {
              pts.list(0, "a point", 2, 2).number(1, {"m", Range::closed(-0.5, 0.5)});
            }),
            "test.yaml: 'points[0][1]' = 1 is out of range: allowed [-0.5, 0.5] m");
  const ac::YamlList items = s.list("items", "a list of items");
  EXPECT_EQ(items.section(0).key("a"), "items[0].a");
  EXPECT_EQ(refusal([&] { items.section(1); }), "test.yaml: 'items[1]' must be a mapping");
  EXPECT_EQ(refusal([&] { s.list("scalar", "a list of names"); }),
            "test.yaml: 'scalar' must be a list of names");
  EXPECT_EQ(refusal([&] { s.list("none", "a list of at least one trailer", 1); }),
            "test.yaml: 'none' is required: a list of at least one trailer");
  EXPECT_TRUE(s.list("none2", "optional").empty());
}

TEST(YamlReader, FilesAreNamed) {
  EXPECT_EQ(refusal([] { ac::loadYamlFile("/nonexistent/x.yaml", "vehicle"); }),
            "/nonexistent/x.yaml: cannot open vehicle file");
  EXPECT_NE(refusal([] {
              ac::parseYamlText("a: [1, 2", "f.yaml", "world");
            }).find("f.yaml: not valid YAML: "),
            std::string::npos);
  EXPECT_EQ(refusal([] { ac::parseYamlText("- 1\n- 2\n", "f.yaml", "world"); }),
            "f.yaml: the world file must be a mapping");
  EXPECT_EQ(refusal([] { ac::parseYamlText("", "f.yaml", "world"); }),
            "f.yaml: the world file must be a mapping");
  const std::string path = testing::TempDir() + "/yaml_reader_test.yaml";
  std::ofstream(path) << "k: 3\n";
  EXPECT_EQ(ac::loadYamlFile(path, "test")["k"].as<int>(), 3);
}

TEST(YamlReader, OneSectionFiles) {
  // With the section key, at the top level, empty: the same keys and paths.
  for (const char* text : {"wheel: {limit_deg: 60}\n", "limit_deg: 60\n"}) {
    YamlSection s = ac::oneSection(text, "wheel.yaml", "wheel");
    EXPECT_DOUBLE_EQ(s.number("limit_deg", 0, {"deg", Range::closed(0, 90)}), 60.0);
    EXPECT_NO_THROW(s.rejectUnknown());
  }
  YamlSection e = ac::oneSection("", "wheel.yaml", "wheel");
  EXPECT_DOUBLE_EQ(e.number("limit_deg", 45, {"deg", Range::closed(0, 90)}), 45.0);
  EXPECT_EQ(refusal([] { ac::oneSection("wheel: {}\nextra: 1\n", "wheel.yaml", "wheel"); }),
            "wheel.yaml: 'extra' is not a known key (known here: wheel)");
  EXPECT_EQ(refusal([] {
              YamlSection s = ac::oneSection("wheel: {limit_deg: 100}", "wheel.yaml", "wheel");
              s.number("limit_deg", 0, {"deg", Range::closed(0, 90)});
            }),
            "wheel.yaml: 'wheel.limit_deg' = 100 is out of range: allowed [0, 90] deg");
  EXPECT_EQ(refusal([] { ac::oneSection("wheel: 3", "wheel.yaml", "wheel"); }),
            "wheel.yaml: 'wheel' must be a mapping");
}

struct Icp {
  double threshold = 0.5;  // [m]
  double angle = 0.1;      // [rad]
  int iterations = 50;
};

const std::vector<ac::FieldSpec<Icp>>& icpTable() {
  static const std::vector<ac::FieldSpec<Icp>> t = {
      {"threshold", {"m", Range::leftOpen(0, 5)}, &Icp::threshold, "correspondence distance"},
      {"angle", {"deg", Range::closed(0, 45), ac::kDeg}, &Icp::angle, "rotation step"},
      {"iterations", {"", Range::closed(1, 1000)}, &Icp::iterations, "iterations"},
  };
  return t;
}

TEST(YamlReader, TablesOfFields) {
  Icp p;
  YamlSection s = top("icp: {threshold: 0.2, angle: 10}");
  YamlSection icp = s.section("icp");
  ac::readFields(icp, p, icpTable());
  icp.rejectUnknown();
  EXPECT_DOUBLE_EQ(p.threshold, 0.2);
  EXPECT_DOUBLE_EQ(p.angle, 10 * ac::kDeg);
  EXPECT_EQ(p.iterations, 50);  // absent: kept
  EXPECT_NO_THROW(ac::checkFields(p, icpTable(), "icp", "<code>"));
  p.iterations = 0;
  EXPECT_EQ(refusal([&] { ac::checkFields(p, icpTable(), "icp", "<code>"); }),
            "<code>: 'icp.iterations' = 0 is out of range: allowed [1, 1000]");
  p.threshold = std::nan("");
  const auto problems = ac::fieldProblems(p, icpTable());  // every field outside, in table order
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_EQ(problems[0], "'threshold' = nan is out of range: allowed (0, 5] m");
  EXPECT_EQ(problems[1], "'iterations' = 0 is out of range: allowed [1, 1000]");
  p.threshold = 0.2;
  p.iterations = 5;
  p.angle = 50 * ac::kDeg;
  EXPECT_NE(
      refusal([&] { ac::checkFields(p, icpTable(), "icp", "<code>"); }).find("'icp.angle' = 50"),
      std::string::npos);
  Icp q;
  YamlSection bad = top("icp: {iterations: 2.5}");
  YamlSection b = bad.section("icp");
  EXPECT_EQ(refusal([&] { ac::readFields(b, q, icpTable()); }),
            "test.yaml: 'icp.iterations' = 2.5 must be an integer");
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
