#include "common/yaml_reader.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace spotkick {
namespace {

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlReader, ReadsTypedValuesAndDefaults) {
  YamlDocument doc = YamlDocument::parse("a: 1.5\nb: 3\nc: true\nd: hi\n", "t.yaml");
  YamlMap m = doc.root_map();
  EXPECT_DOUBLE_EQ(m.get_double("a", 0), 1.5);
  EXPECT_EQ(m.get_int("b", 0, 0, 10), 3);
  EXPECT_TRUE(m.get_bool("c", false));
  EXPECT_EQ(m.get_string("d"), "hi");
  EXPECT_DOUBLE_EQ(m.get_double("missing", 7.0), 7.0);
  EXPECT_NO_THROW(m.finish());
}

TEST(YamlReader, UnknownKeyNamesFileLineAndKey) {
  YamlDocument doc = YamlDocument::parse("a: 1\nsub:\n  x: 1\n  typo: 2\n", "s.yaml");
  YamlMap m = doc.root_map();
  m.get_double("a", 0);
  YamlMap sub = m.at("sub").as_map();
  sub.get_double("x", 0);
  EXPECT_EQ(error_of([&] { sub.finish(); }), "s.yaml:4: key 'sub.typo': unknown key");
}

TEST(YamlReader, SyntaxErrorNamesTheLine) {
  const std::string e = error_of([] { YamlDocument::parse("a: 1\nb: [1, 2\n", "bad.yaml"); });
  EXPECT_NE(e.find("bad.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(YamlReader, WrongTypeRangeAndNonFiniteAreErrors) {
  YamlDocument doc = YamlDocument::parse("a: abc\nb: -1\nc: .nan\nd: 1e999\n", "v.yaml");
  YamlMap m = doc.root_map();
  EXPECT_EQ(error_of([&] { m.get_double("a", 0); }),
            "v.yaml:1: key 'a': expected a number, got 'abc'");
  EXPECT_EQ(error_of([&] { m.get_double("b", 0, 0.0); }),
            "v.yaml:2: key 'b': value '-1' must not be negative");
  EXPECT_NE(error_of([&] { m.get_double("c", 0); }).find("key 'c'"), std::string::npos);
  EXPECT_NE(error_of([&] { m.get_double("d", 0); }).find("out of range"), std::string::npos);
}

TEST(YamlReader, MissingFileEmptyFileAndDirectoryAreErrors) {
  EXPECT_EQ(error_of([] { YamlDocument::load("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: cannot open: no such file");
  EXPECT_EQ(error_of([] { YamlDocument::load("/tmp"); }), "/tmp: is a directory, not a file");
  EXPECT_EQ(error_of([] { YamlDocument::parse("", "e.yaml").root_map(); }), "e.yaml: empty file");
  EXPECT_EQ(error_of([] { YamlDocument::parse("- 1\n- 2\n", "l.yaml").root_map(); }),
            "l.yaml:1: top level must be a mapping of keys");
}

TEST(YamlReader, MissingRequiredKeyNamesIt) {
  YamlDocument doc = YamlDocument::parse("a: 1\n", "r.yaml");
  YamlMap m = doc.root_map();
  EXPECT_EQ(error_of([&] { m.at("needed"); }), "r.yaml:1: key 'needed': missing required key");
}

}  // namespace
}  // namespace spotkick
