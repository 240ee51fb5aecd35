#include "common/yaml_reader.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/input_file.hpp"

namespace spotkick {

namespace {

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "null";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  return "a mapping";
}

int node_line(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

}  // namespace

// ---------------------------------------------------------------- YamlDocument

YamlDocument YamlDocument::load(const std::string& path) {
  check_input_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "", "cannot open for reading");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), path);
}

namespace {

// The line of a second document in TEXT (a `---` or `...` marker line after content), or 0.
// YAML::Load reads only the first document; YAML::LoadAll would tell, but it loops forever on
// some malformed input (found by fuzz_scenario), so the markers are found by hand.
int second_document_line(const std::string& text) {
  bool content = false;
  int line_no = 0;
  for (size_t at = 0; at < text.size();) {
    const size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = text.substr(at, end - at);
    ++line_no;
    const bool marker = (line.rfind("---", 0) == 0 || line.rfind("...", 0) == 0) &&
                        (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    const size_t first = line.find_first_not_of(" \t\r");
    if (marker && content) return line_no;
    if (!marker && first != std::string::npos && line[first] != '#') content = true;
    at = end + 1;
  }
  return 0;
}

}  // namespace

YamlDocument YamlDocument::parse(const std::string& text, const std::string& file_name) {
  YamlDocument doc;
  doc.file_ = file_name;
  if (text.find('\0') != std::string::npos)
    throw_input_error(file_name, 0, "", "binary data (NUL byte), not YAML");
  if (const int second = second_document_line(text))
    throw_input_error(file_name, second, "",
                      "a second YAML document (after '---'): a file holds one");
  try {
    doc.root_ = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw_input_error(file_name, e.mark.line >= 0 ? e.mark.line + 1 : 0, "",
                      "YAML syntax error: " + e.msg);
  }
  return doc;
}

YamlMap YamlDocument::root_map() const {
  if (!root_.IsDefined() || root_.IsNull()) throw_input_error(file_, 0, "", "empty file");
  if (!root_.IsMap())
    throw_input_error(file_, node_line(root_), "", "top level must be a mapping of keys");
  return YamlMap(root_, file_, "");
}

// ---------------------------------------------------------------- YamlValue

int YamlValue::line() const { return node_line(node_); }

void YamlValue::fail(const std::string& message) const {
  throw_input_error(file_, line(), key_, message);
}

std::string YamlValue::text() const { return describe(node_); }

double YamlValue::as_double() const {
  if (!node_.IsScalar()) fail("expected a number, got " + text());
  const std::string& s = node_.Scalar();
  // Reject what YAML would call .nan/.inf as well as non-numbers: a config never needs them.
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(s.c_str(), &end);
  if (s.empty() || end == s.c_str() || *end != '\0') fail("expected a number, got " + text());
  if (!std::isfinite(x) || errno == ERANGE) fail("number out of range: " + text());
  return x;
}

long long YamlValue::as_int() const {
  if (!node_.IsScalar()) fail("expected an integer, got " + text());
  const std::string& s = node_.Scalar();
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end == s.c_str() || *end != '\0') fail("expected an integer, got " + text());
  if (errno == ERANGE) fail("integer out of range: " + text());
  return x;
}

bool YamlValue::as_bool() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
  }
  fail("expected true or false, got " + text());
}

std::string YamlValue::as_string() const {
  if (!node_.IsScalar()) fail("expected a string, got " + text());
  return node_.Scalar();
}

YamlMap YamlValue::as_map() const {
  if (!node_.IsMap()) fail("expected a mapping, got " + text());
  return YamlMap(node_, file_, key_);
}

std::vector<YamlValue> YamlValue::as_list() const {
  if (!node_.IsSequence()) fail("expected a list, got " + text());
  std::vector<YamlValue> out;
  for (size_t i = 0; i < node_.size(); ++i)
    out.emplace_back(node_[i], file_, key_ + "[" + std::to_string(i) + "]");
  return out;
}

std::vector<double> YamlValue::as_doubles(size_t n) const {
  const std::vector<YamlValue> items = as_list();
  if (n != 0 && items.size() != n)
    fail("expected a list of " + std::to_string(n) + " numbers, got " +
         std::to_string(items.size()));
  std::vector<double> out;
  for (const YamlValue& item : items) out.push_back(item.as_double());
  return out;
}

// ---------------------------------------------------------------- YamlMap

YamlMap::YamlMap(YAML::Node node, std::string file, std::string prefix)
    : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)) {
  // yaml-cpp keeps every entry of a repeated key and node_[key] finds only the first, so
  // `a: 1` then `a: 2` would silently read 1.
  std::set<std::string> seen;
  for (auto it = node_.begin(); it != node_.end(); ++it)
    if (!seen.insert(it->first.Scalar()).second)
      throw_input_error(file_, node_line(it->first), full_key(it->first.Scalar()),
                        "duplicate key (also given above)");
}

std::string YamlMap::full_key(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

bool YamlMap::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

std::vector<std::string> YamlMap::keys() const {
  std::vector<std::string> out;
  for (auto it = node_.begin(); it != node_.end(); ++it) out.push_back(it->first.Scalar());
  return out;
}

std::optional<YamlValue> YamlMap::maybe(const std::string& key) {
  used_.insert(key);
  const YAML::Node child = node_[key];
  if (!child) return std::nullopt;
  return YamlValue(child, file_, full_key(key));
}

YamlValue YamlMap::at(const std::string& key) {
  std::optional<YamlValue> v = maybe(key);
  if (!v) throw_input_error(file_, line(), full_key(key), "missing required key");
  return *v;
}

double YamlMap::get_double(const std::string& key, double fallback, double lo, double hi) {
  const std::optional<YamlValue> v = maybe(key);
  if (!v) return fallback;
  return require_range(*v, v->as_double(), lo, hi);
}

double YamlMap::get_required_double(const std::string& key, double lo, double hi) {
  const YamlValue v = at(key);
  return require_range(v, v.as_double(), lo, hi);
}

long long YamlMap::get_int(const std::string& key, long long fallback, long long lo, long long hi) {
  const std::optional<YamlValue> v = maybe(key);
  if (!v) return fallback;
  const long long x = v->as_int();
  if (x < lo || x > hi)
    v->fail("value " + v->text() + " outside [" + std::to_string(lo) + ", " + std::to_string(hi) +
            "]");
  return x;
}

bool YamlMap::get_bool(const std::string& key, bool fallback) {
  const std::optional<YamlValue> v = maybe(key);
  return v ? v->as_bool() : fallback;
}

std::string YamlMap::get_string(const std::string& key, const std::string& fallback) {
  const std::optional<YamlValue> v = maybe(key);
  return v ? v->as_string() : fallback;
}

std::string YamlMap::get_string(const std::string& key) { return at(key).as_string(); }

void YamlMap::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (used_.count(key) == 0)
      throw_input_error(file_, node_line(it->first), full_key(key), "unknown key");
  }
}

int YamlMap::line() const { return node_line(node_); }

void YamlMap::fail(const std::string& message) const {
  throw_input_error(file_, line(), prefix_, message);
}

double require_range(const YamlValue& v, double x, double lo, double hi) {
  if (x < lo || x > hi) {
    std::ostringstream msg;
    msg << "value " << v.text() << " outside [" << lo << ", " << hi << "]";
    if (lo == 0 && hi >= kHuge) msg.str("value " + v.text() + " must not be negative");
    v.fail(msg.str());
  }
  return x;
}

}  // namespace spotkick
