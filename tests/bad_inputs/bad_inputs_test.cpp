// The bad-input corpus (issue 8): each line of cases.txt runs the spotkick CLI on a malformed
// file and requires its exit status (2 for bad input), the message fragment on stderr, and
// no signal. One test per line, named after the line number and the file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "tests/support/source_paths.hpp"

namespace {

const std::string kDir = std::string(SPOTKICK_SOURCE_DIR) + "/tests/bad_inputs";

struct Case {
  int line = 0;
  int status = 2;
  std::string args;      ///< with @DIR@ and @ASSETS@ replaced
  std::string fragment;  ///< must occur in stderr (empty: anything)
  std::string bug;       ///< non-empty: a known bug, reported as skipped until fixed
};

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t");
  const size_t e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::vector<Case> read_cases() {
  std::vector<Case> out;
  std::ifstream in(kDir + "/cases.txt");
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    if (trim(text).empty() || trim(text)[0] == '#') continue;
    std::vector<std::string> fields;
    for (size_t from = 0;;) {
      const size_t bar = text.find(" | ", from);
      fields.push_back(trim(text.substr(from, bar == std::string::npos ? bar : bar - from)));
      if (bar == std::string::npos) break;
      from = bar + 3;
    }
    Case c;
    c.line = n;
    if (fields.size() < 3 || fields.size() > 4) {
      c.status = -1;  // reported by the test
      c.args = text;
      out.push_back(c);
      continue;
    }
    c.status = std::atoi(fields[0].c_str());
    c.args = replace_all(replace_all(fields[1], "@DIR@", kDir), "@ASSETS@",
                         std::string(SPOTKICK_SOURCE_DIR) + "/assets");
    c.fragment = fields[2];
    if (fields.size() == 4) c.bug = fields[3];
    out.push_back(c);
  }
  return out;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// What gtest prints for a failing case, instead of its bytes.
void PrintTo(const Case& c, std::ostream* os) { *os << "cases.txt:" << c.line << ": " << c.args; }

class BadInput : public ::testing::TestWithParam<Case> {};

TEST_P(BadInput, ExitsWithStatusAndMessage) {
  const Case& c = GetParam();
  ASSERT_GE(c.status, 0) << "cases.txt:" << c.line
                         << ": expected STATUS | ARGS | FRAGMENT: " << c.args;
  const std::string base = ::testing::TempDir() + "/bad_input_" + std::to_string(::getpid()) + "_" +
                           std::to_string(c.line);
  // exec: the shell's status is then spotkick's own (a signal shows as WIFSIGNALED).
  const std::string cmd =
      "exec " + std::string(SPOTKICK_BIN) + " " + c.args + " >" + base + ".out 2>" + base + ".err";
  const int raw = std::system(cmd.c_str());
  const std::string err = slurp(base + ".err");
  const bool signalled = WIFSIGNALED(raw) || (WIFEXITED(raw) && WEXITSTATUS(raw) > 128);
  const int status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  const bool fragment_ok = c.fragment.empty() || err.find(c.fragment) != std::string::npos;
  const bool prefix_ok = c.status != 2 || err.find("spotkick: error: ") != std::string::npos;
  const bool ok = !signalled && status == c.status && fragment_ok && prefix_ok;
  const std::string got =
      "got status " + std::to_string(status) + (signalled ? " (signal)" : "") + ", stderr:\n" + err;
  if (!c.bug.empty()) {
    if (ok) FAIL() << "cases.txt:" << c.line << ": passes now; delete the known-bug note";
    GTEST_SKIP() << "cases.txt:" << c.line << ": " << c.bug << "\n" << got;
  }
  EXPECT_FALSE(signalled) << "killed by a signal: spotkick " << c.args << "\n" << got;
  EXPECT_EQ(status, c.status) << "spotkick " << c.args << "\n" << got;
  EXPECT_TRUE(fragment_ok) << "stderr lacks \"" << c.fragment << "\": spotkick " << c.args << "\n"
                           << got;
  EXPECT_TRUE(prefix_ok) << "bad input must be reported as 'spotkick: error: ...'\n" << got;
}

// Test name: the line and the case file, e.g. L12_fsm_empty_yaml.
std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  std::string file;
  std::istringstream words(c.args);
  for (std::string w; words >> w;)
    if (w.find(kDir) == 0) file = w.substr(kDir.size() + 1);  // the last one: the bad file
  std::string name = "L" + std::to_string(c.line) + "_" + (file.empty() ? "case" : file);
  for (char& ch : name)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(read_cases()), case_name);

TEST(BadInputCorpus, ManifestIsNotEmpty) { EXPECT_GT(read_cases().size(), 100u); }

}  // namespace
