// Strict YAML reading for every human-edited file: every key must be known, every value
// must have the right type and range, and every error names file, line, key and value.
//
//   YamlDocument doc = YamlDocument::load(path);
//   YamlMap top = doc.root_map();
//   double r = top.get_or("radius_m", 0.07, positive);
//   top.finish();   // throws on any key that was never read
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace spotkick {

class YamlMap;
class YamlValue;

/// Bound used for "no limit" in range-checked getters.
constexpr double kHuge = 1e300;

/// A loaded YAML file. Owns the node tree; maps and values refer to it by file name.
class YamlDocument {
 public:
  /// Reads and parses PATH. Throws InputError naming the file (missing, a directory,
  /// unreadable, syntax error with its line).
  static YamlDocument load(const std::string& path);
  /// Parses TEXT as if it came from FILE_NAME (tests, fuzzers).
  static YamlDocument parse(const std::string& text, const std::string& file_name);

  const std::string& file() const { return file_; }
  /// The top-level mapping; throws when the document is empty or not a mapping.
  YamlMap root_map() const;
  /// The parsed document as it is (a program that composes documents, e.g. overrides).
  const YAML::Node& node() const { return root_; }

 private:
  std::string file_;
  YAML::Node root_;
};

/// One value inside a document, with the key path used in error messages.
class YamlValue {
 public:
  YamlValue(YAML::Node node, std::string file, std::string key)
      : node_(std::move(node)), file_(std::move(file)), key_(std::move(key)) {}

  int line() const;  ///< 1-based line of the value
  const std::string& key() const { return key_; }
  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

  double as_double() const;  ///< finite number
  long long as_int() const;  ///< integer without fraction
  bool as_bool() const;
  std::string as_string() const;
  YamlMap as_map() const;
  std::vector<YamlValue> as_list() const;
  /// A list of exactly N finite numbers (N = 0: any length).
  std::vector<double> as_doubles(size_t n = 0) const;
  /// The scalar text as written, for messages.
  std::string text() const;

  [[noreturn]] void fail(const std::string& message) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string key_;
};

/// A mapping that remembers which keys were read, so unknown keys are errors.
class YamlMap {
 public:
  YamlMap(YAML::Node node, std::string file, std::string prefix);

  bool has(const std::string& key) const;
  /// The mapping's keys in document order (for maps keyed by user names).
  std::vector<std::string> keys() const;
  /// The value at KEY; throws when missing.
  YamlValue at(const std::string& key);
  std::optional<YamlValue> maybe(const std::string& key);

  /// A finite number in [lo, hi]; FALLBACK when the key is absent.
  double get_double(const std::string& key, double fallback, double lo = -kHuge, double hi = kHuge);
  /// A required finite number in [lo, hi].
  double get_required_double(const std::string& key, double lo = -kHuge, double hi = kHuge);
  long long get_int(const std::string& key, long long fallback, long long lo, long long hi);
  bool get_bool(const std::string& key, bool fallback);
  std::string get_string(const std::string& key, const std::string& fallback);
  std::string get_string(const std::string& key);

  /// Throws if any key of the mapping was never read ("unknown key").
  void finish() const;

  int line() const;
  const std::string& file() const { return file_; }
  const std::string& prefix() const { return prefix_; }
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string full_key(const std::string& key) const;
  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string> used_;
};

/// Reads the optional sub-mapping KEY of TOP with READ(YamlMap&), then refuses the keys
/// READ did not take (every loader's `section: {...}` blocks).
template <typename F>
void read_section(YamlMap& top, const std::string& key, F read) {
  if (std::optional<YamlValue> v = top.maybe(key)) {
    YamlMap m = v->as_map();
    read(m);
    m.finish();
  }
}

/// Throws via V.fail unless lo <= x <= hi; returns x.
double require_range(const YamlValue& v, double x, double lo, double hi);

}  // namespace spotkick
