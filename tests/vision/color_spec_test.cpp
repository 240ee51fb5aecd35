// The colour file loader: the shipped files load, and every kind of mistake is rejected
// with a message naming file:line, the key and the bad value.
#include "vision/color_spec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "tests/support/source_paths.hpp"

namespace spotkick::vision {
namespace {

const std::string kTable =
    "lambda_table: [[20, 0.15], [40, 0.25], [80, 0.45], [160, 0.5], [320, 0.5],\n"
    "               [640, 0.45], [1280, 0.4], [2560, 0.4], [5120, 0.35], [10240, 0.3]]\n";

// A valid file: line 1 a, lines 2-3 the table, line 4 classes, the ball on lines 5-8,
// the line class on lines 9-12.
std::string good_file() {
  return "a: 0.5\n" + kTable +
         "classes:\n"
         "  - name: ball\n"
         "    kind: chromatic\n"
         "    strict: {hue: [4, 20], sat_min: 90, int: [40, 255]}\n"
         "    loose:  {hue: [250, 26], sat_min: 60, int: [20, 255]}\n"
         "  - name: line\n"
         "    kind: achromatic\n"
         "    strict: {int: [200, 255], sat_max: 40}\n"
         "    loose:  {int: [170, 255], sat_max: 70}\n";
}

// Replaces the first occurrence of FROM in the good file by TO.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = good_file();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

// The message of the InputError that parsing TEXT throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    parse_color_spec(text, "colors.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_HAS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << (haystack)

TEST(ColorSpec, ParsesTheDesignExample) {
  const ColorSpec spec = parse_color_spec(good_file(), "colors.yaml");
  EXPECT_DOUBLE_EQ(spec.a, 0.5);
  ASSERT_EQ(spec.lambda_table.size(), 10u);
  EXPECT_DOUBLE_EQ(spec.lambda_table[9].n_pixels, 10240);
  EXPECT_DOUBLE_EQ(spec.lambda_table[9].min_lambda, 0.3);
  ASSERT_EQ(spec.classes.size(), 2u);
  const ColorClass& ball = spec.classes[0];
  EXPECT_EQ(ball.kind, ColorKind::chromatic);
  EXPECT_EQ(ball.loose.hue_lo, 250);
  EXPECT_EQ(ball.loose.hue_hi, 26);
  EXPECT_EQ(ball.strict.sat_min, 90);
  EXPECT_EQ(ball.strict.sat_max, 255);  // chromatic: no upper bound
  const ColorClass& line = spec.classes[1];
  EXPECT_EQ(line.kind, ColorKind::achromatic);
  EXPECT_EQ(line.strict.int_lo, 200);
  EXPECT_EQ(line.loose.sat_max, 70);
  EXPECT_EQ(line.loose.hue_lo, 0);  // achromatic: any hue
  EXPECT_EQ(line.loose.hue_hi, 255);
  EXPECT_EQ(spec.index_of("line"), 1);
  EXPECT_EQ(spec.index_of("keeper"), -1);
}

TEST(ColorSpec, BoxContainsWrapsHueThroughZero) {
  ColorBox box;
  box.hue_lo = 250;
  box.hue_hi = 5;
  box.sat_min = 10;
  box.int_lo = 20;
  box.int_hi = 30;
  EXPECT_TRUE(box.contains(252, 10, 20));
  EXPECT_TRUE(box.contains(0, 255, 30));
  EXPECT_TRUE(box.contains(5, 100, 25));
  EXPECT_FALSE(box.contains(6, 100, 25));
  EXPECT_FALSE(box.contains(249, 100, 25));
  EXPECT_FALSE(box.contains(0, 9, 25));
  EXPECT_FALSE(box.contains(0, 100, 31));
}

TEST(ColorSpec, ShippedFilesLoad) {
  for (const char* name : {"default.yaml", "dim.yaml"}) {
    const ColorSpec spec =
        load_color_spec(std::string(SPOTKICK_SOURCE_DIR) + "/assets/colors/" + name);
    ASSERT_EQ(spec.classes.size(), 5u) << name;
    const char* order[] = {"ball", "goal", "keeper", "field", "line"};
    for (int j = 0; j < 5; ++j) EXPECT_EQ(spec.classes[j].name, order[j]) << name;
    EXPECT_EQ(spec.classes[4].kind, ColorKind::achromatic);
    ASSERT_EQ(spec.lambda_table.size(), 10u);
  }
}

TEST(ColorSpec, LooseBoxMustContainStrict) {
  const std::string e = error_of(edited("hue: [250, 26]", "hue: [6, 26]"));
  EXPECT_HAS(e, "colors.yaml:8: key 'classes[0].loose'");
  EXPECT_HAS(e, "loose box does not contain the strict box");
  EXPECT_HAS(e, "hue [4, 20]");
  EXPECT_HAS(error_of(edited("sat_max: 70", "sat_max: 30")), "sat_max 40 above the loose 30");
  EXPECT_HAS(error_of(edited("int: [20, 255]", "int: [50, 255]")),
             "int [40, 255] not inside [50, 255]");
  EXPECT_HAS(error_of(edited("sat_min: 60", "sat_min: 95")), "sat_min 90 below the loose 95");
}

TEST(ColorSpec, BoundsOutsideAByteAreRejected) {
  const std::string e = error_of(edited("int: [40, 255]", "int: [40, 256]"));
  EXPECT_HAS(e, "colors.yaml:7: key 'classes[0].strict.int[1]'");
  EXPECT_HAS(e, "'256' outside [0, 255]");
  EXPECT_HAS(error_of(edited("sat_min: 90", "sat_min: -1")), "key 'classes[0].strict.sat_min'");
  EXPECT_HAS(error_of(edited("int: [200, 255]", "int: [200, 100]")),
             "colors.yaml:11: key 'classes[1].strict.int': interval [200, 100] is empty");
  EXPECT_HAS(error_of(edited("hue: [4, 20]", "hue: [4, 20, 30]")), "expected [lo, hi]");
  EXPECT_HAS(error_of(edited("sat_min: 90", "sat_min: 9.5")), "expected an integer, got '9.5'");
}

TEST(ColorSpec, UnknownAndMisplacedKeysAreRejected) {
  EXPECT_HAS(error_of(edited("a: 0.5", "a: 0.5\nb: 1")), "colors.yaml:2: key 'b': unknown key");
  // sat_max belongs to achromatic boxes only.
  EXPECT_HAS(error_of(edited("sat_min: 90,", "sat_min: 90, sat_max: 200,")),
             "colors.yaml:7: key 'classes[0].strict.sat_max': unknown key");
  EXPECT_HAS(error_of(edited("    kind: achromatic", "    kind: achromatic\n    colour: 1")),
             "colors.yaml:11: key 'classes[1].colour': unknown key");
  EXPECT_HAS(error_of(edited("{int: [200, 255], sat_max: 40}", "{hue: [1, 2], int: [200, 255]}")),
             "key 'classes[1].strict.hue': unknown key");
}

TEST(ColorSpec, WrongKindAndMissingKeysAreRejected) {
  const std::string e = error_of(edited("kind: chromatic", "kind: shiny"));
  EXPECT_HAS(e, "colors.yaml:6: key 'classes[0].kind': wrong kind 'shiny'");
  EXPECT_HAS(error_of(edited("    loose:  {hue: [250, 26], sat_min: 60, int: [20, 255]}\n", "")),
             "key 'classes[0].loose': missing required key");
  EXPECT_HAS(error_of(edited("a: 0.5\n", "")), "key 'a': missing required key");
  EXPECT_HAS(error_of(edited("a: 0.5", "a: fast")), "colors.yaml:1: key 'a': expected a number");
  EXPECT_HAS(error_of(edited("name: line", "name: ball")),
             "colors.yaml:9: key 'classes[1].name': duplicate class name 'ball'");
}

TEST(ColorSpec, LambdaTableMustAscend) {
  EXPECT_HAS(
      error_of(edited("[80, 0.45]", "[30, 0.45]")),
      "colors.yaml:2: key 'lambda_table[2]': lambda table not ascending: 30 pixels after 40");
  EXPECT_HAS(error_of(edited("[80, 0.45]", "[80, 1.5]")),
             "key 'lambda_table[2]': lambda outside [0, 1]: 80 pixels, lambda 1.5");
  EXPECT_HAS(error_of(edited("[80, 0.45]", "[80]")), "expected a list of 2 numbers");
  EXPECT_HAS(error_of(edited(kTable, "lambda_table: []\n")), "at least one row");
}

TEST(ColorSpec, AtMostSixteenClasses) {
  std::string text = "a: 0.5\n" + kTable + "classes:\n";
  for (int j = 0; j < 17; ++j)
    text += "  - {name: c" + std::to_string(j) +
            ", kind: achromatic, strict: {int: [1, 2]}, loose: {int: [0, 3]}}\n";
  EXPECT_HAS(error_of(text), "colors.yaml:5: key 'classes': more than 16 classes (17)");
  const size_t last = text.rfind("  - {name: c16");
  EXPECT_EQ(parse_color_spec(text.substr(0, last), "x.yaml").classes.size(), 16u);
}

TEST(ColorSpec, MissingFileNamesThePath) {
  try {
    load_color_spec("/nonexistent/colors.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_HAS(e.what(), "/nonexistent/colors.yaml");
  }
}

TEST(LambdaThreshold, EveryRowMidpointsAndBothEnds) {
  const ColorSpec spec = parse_color_spec(good_file(), "colors.yaml");
  const double rows[][2] = {{20, 0.15},  {40, 0.25},  {80, 0.45},  {160, 0.5},   {320, 0.5},
                            {640, 0.45}, {1280, 0.4}, {2560, 0.4}, {5120, 0.35}, {10240, 0.3}};
  for (const auto& row : rows)
    EXPECT_DOUBLE_EQ(lambda_threshold(spec.lambda_table, row[0]), row[1]);
  for (int k = 0; k + 1 < 10; ++k) {
    const double mid_n = 0.5 * (rows[k][0] + rows[k + 1][0]);
    EXPECT_NEAR(lambda_threshold(spec.lambda_table, mid_n), 0.5 * (rows[k][1] + rows[k + 1][1]),
                1e-12);
  }
  // A quarter of the way from 20 to 40: 0.15 + 0.25 * 0.10.
  EXPECT_NEAR(lambda_threshold(spec.lambda_table, 25), 0.175, 1e-12);
  EXPECT_TRUE(std::isinf(lambda_threshold(spec.lambda_table, 19.999)));
  EXPECT_TRUE(std::isinf(lambda_threshold(spec.lambda_table, 0)));
  EXPECT_DOUBLE_EQ(lambda_threshold(spec.lambda_table, 10241), 0.3);
  EXPECT_DOUBLE_EQ(lambda_threshold(spec.lambda_table, 1e9), 0.3);
}

}  // namespace
}  // namespace spotkick::vision
