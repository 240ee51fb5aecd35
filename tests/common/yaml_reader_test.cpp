#include "common/yaml_reader.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include "common/error.hpp"
#include "common/input_file.hpp"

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
  // strtod's own spellings of NaN and infinity parse as numbers: still refused.
  YamlDocument words = YamlDocument::parse("n: nan\ni: inf\nj: -Infinity\n", "w.yaml");
  YamlMap w = words.root_map();
  EXPECT_EQ(error_of([&] { w.get_double("n", 0); }),
            "w.yaml:1: key 'n': number out of range: 'nan'");
  EXPECT_EQ(error_of([&] { w.get_double("i", 0); }),
            "w.yaml:2: key 'i': number out of range: 'inf'");
  EXPECT_EQ(error_of([&] { w.get_double("j", 0); }),
            "w.yaml:3: key 'j': number out of range: '-Infinity'");
}

TEST(YamlReader, MissingFileEmptyFileAndDirectoryAreErrors) {
  EXPECT_EQ(error_of([] { YamlDocument::load("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: cannot open: no such file");
  EXPECT_EQ(error_of([] { YamlDocument::load("/tmp"); }), "/tmp: is a directory, not a file");
  EXPECT_EQ(error_of([] { YamlDocument::parse("", "e.yaml").root_map(); }), "e.yaml: empty file");
  EXPECT_EQ(error_of([] { YamlDocument::parse("- 1\n- 2\n", "l.yaml").root_map(); }),
            "l.yaml:1: top level must be a mapping of keys");
}

TEST(YamlReader, DevicesFifosHugeFilesAndSecondDocumentsAreErrors) {
  EXPECT_EQ(error_of([] { YamlDocument::load("/dev/zero"); }),
            "/dev/zero: not a regular file (a device, FIFO or socket)");
  const std::string fifo = ::testing::TempDir() + "/yaml_fifo_" + std::to_string(::getpid());
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(error_of([&] { YamlDocument::load(fifo); }),
            fifo + ": not a regular file (a device, FIFO or socket)");
  ::unlink(fifo.c_str());
  const std::string big = ::testing::TempDir() + "/yaml_big.yaml";
  std::ofstream(big) << "a: 1\n" << std::string(kMaxConfigBytes, '#');
  EXPECT_EQ(error_of([&] { YamlDocument::load(big); }),
            big + ": " + std::to_string(kMaxConfigBytes + 5) +
                " bytes: larger than the 8 MiB an input file may be");
  std::ofstream(big) << "a: 1\n" << std::string(1000, '#');  // small again: accepted
  EXPECT_EQ(error_of([&] { YamlDocument::load(big).root_map(); }), "");
  EXPECT_EQ(error_of([] { YamlDocument::parse("a: 1\n---\nb: 2\n", "two.yaml"); }),
            "two.yaml:2: a second YAML document (after '---'): a file holds one");
  // A leading document marker is one document.
  EXPECT_EQ(error_of([] { YamlDocument::parse("---\na: 1\n", "one.yaml").root_map(); }), "");
}

TEST(YamlReader, ARepeatedKeyIsAnErrorAtItsSecondLine) {
  // yaml-cpp keeps both entries and node[key] finds the first: `a: 1` then `a: 2` would read 1.
  EXPECT_EQ(error_of([] { YamlDocument::parse("a: 1\nb: 2\na: 3\n", "d.yaml").root_map(); }),
            "d.yaml:3: key 'a': duplicate key (also given above)");
  EXPECT_EQ(error_of([] {
              YamlMap m = YamlDocument::parse("s:\n  x: 1\n  x: 2\n", "n.yaml").root_map();
              m.at("s").as_map();
            }),
            "n.yaml:3: key 's.x': duplicate key (also given above)");
}

TEST(YamlReader, MissingRequiredKeyNamesIt) {
  YamlDocument doc = YamlDocument::parse("a: 1\n", "r.yaml");
  YamlMap m = doc.root_map();
  EXPECT_EQ(error_of([&] { m.at("needed"); }), "r.yaml:1: key 'needed': missing required key");
}

}  // namespace
}  // namespace spotkick
