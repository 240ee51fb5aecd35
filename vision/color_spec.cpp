#include "vision/color_spec.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <tuple>

#include "common/error.hpp"
#include "common/yaml_reader.hpp"

namespace spotkick::vision {

namespace {

// Whether hue H lies in [lo, hi], wrapping through 0 when lo > hi.
bool hue_in(int h, int lo, int hi) {
  return lo <= hi ? (h >= lo && h <= hi) : (h >= lo || h <= hi);
}

std::string interval_text(int lo, int hi) {
  return "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
}

// A quantised bound: an integer in 0..255.
int read_byte(const YamlValue& v) {
  const long long x = v.as_int();
  if (x < 0 || x > 255) v.fail("value " + v.text() + " outside [0, 255]");
  return static_cast<int>(x);
}

// An inclusive interval [lo, hi] of quantised values; WRAPS allows lo > hi (hue).
std::pair<int, int> read_interval(const YamlValue& v, bool wraps) {
  const std::vector<YamlValue> items = v.as_list();
  if (items.size() != 2)
    v.fail("expected [lo, hi], got a list of " + std::to_string(items.size()) + " values");
  const int lo = read_byte(items[0]);
  const int hi = read_byte(items[1]);
  if (!wraps && lo > hi) v.fail("interval " + interval_text(lo, hi) + " is empty (lo > hi)");
  return {lo, hi};
}

// One strict or loose box; the keys allowed depend on the class kind.
ColorBox read_box(const YamlValue& v, ColorKind kind) {
  YamlMap m = v.as_map();
  ColorBox box;
  if (kind == ColorKind::chromatic) {
    std::tie(box.hue_lo, box.hue_hi) = read_interval(m.at("hue"), true);
    box.sat_min = read_byte(m.at("sat_min"));
  } else if (const auto sat_max = m.maybe("sat_max")) {
    box.sat_max = read_byte(*sat_max);
  }
  std::tie(box.int_lo, box.int_hi) = read_interval(m.at("int"), false);
  m.finish();
  return box;
}

// Empty string when LOOSE contains STRICT, else which axis breaks it.
std::string containment_problem(const ColorBox& strict, const ColorBox& loose) {
  for (int h = 0; h < 256; ++h) {
    if (hue_in(h, strict.hue_lo, strict.hue_hi) && !hue_in(h, loose.hue_lo, loose.hue_hi))
      return "hue " + interval_text(strict.hue_lo, strict.hue_hi) + " (e.g. " + std::to_string(h) +
             ") not inside " + interval_text(loose.hue_lo, loose.hue_hi);
  }
  if (strict.sat_min < loose.sat_min)
    return "sat_min " + std::to_string(strict.sat_min) + " below the loose " +
           std::to_string(loose.sat_min);
  if (strict.sat_max > loose.sat_max)
    return "sat_max " + std::to_string(strict.sat_max) + " above the loose " +
           std::to_string(loose.sat_max);
  if (strict.int_lo < loose.int_lo || strict.int_hi > loose.int_hi)
    return "int " + interval_text(strict.int_lo, strict.int_hi) + " not inside " +
           interval_text(loose.int_lo, loose.int_hi);
  return "";
}

// One entry of `classes`.
ColorClass read_class(const YamlValue& v, std::set<std::string>& names) {
  YamlMap m = v.as_map();
  ColorClass c;
  const YamlValue name = m.at("name");
  c.name = name.as_string();
  if (c.name.empty()) name.fail("class name must not be empty");
  if (!names.insert(c.name).second) name.fail("duplicate class name " + name.text());
  const YamlValue kind = m.at("kind");
  const std::string k = kind.as_string();
  if (k == "chromatic") {
    c.kind = ColorKind::chromatic;
  } else if (k == "achromatic") {
    c.kind = ColorKind::achromatic;
  } else {
    kind.fail("wrong kind " + kind.text() + ", expected chromatic or achromatic");
  }
  c.strict = read_box(m.at("strict"), c.kind);
  const YamlValue loose = m.at("loose");
  c.loose = read_box(loose, c.kind);
  const std::string problem = containment_problem(c.strict, c.loose);
  if (!problem.empty())
    loose.fail("class '" + c.name + "': loose box does not contain the strict box: " + problem);
  m.finish();
  return c;
}

// Table 1 as [[n_pixels, min_lambda], ...], n_pixels strictly ascending.
std::vector<LambdaRow> read_lambda_table(const YamlValue& v) {
  const std::vector<YamlValue> rows = v.as_list();
  if (rows.empty()) v.fail("lambda table must have at least one row");
  std::vector<LambdaRow> table;
  for (const YamlValue& row : rows) {
    const std::vector<double> xy = row.as_doubles(2);
    std::ostringstream bad;
    bad << xy[0] << " pixels, lambda " << xy[1];
    if (xy[0] <= 0) row.fail("pixel count must be positive: " + bad.str());
    if (xy[1] < 0 || xy[1] > 1) row.fail("lambda outside [0, 1]: " + bad.str());
    if (!table.empty() && xy[0] <= table.back().n_pixels) {
      std::ostringstream msg;
      msg << "lambda table not ascending: " << xy[0] << " pixels after " << table.back().n_pixels;
      row.fail(msg.str());
    }
    table.push_back({xy[0], xy[1]});
  }
  return table;
}

// The whole document.
ColorSpec read_spec(const YamlDocument& doc) {
  YamlMap top = doc.root_map();
  ColorSpec spec;
  spec.a = top.get_required_double("a", 0.0, 255.0);
  spec.lambda_table = read_lambda_table(top.at("lambda_table"));
  const YamlValue classes = top.at("classes");
  const std::vector<YamlValue> items = classes.as_list();
  if (items.empty()) classes.fail("at least one class is needed");
  if (items.size() > static_cast<size_t>(kMaxClasses))
    classes.fail("more than " + std::to_string(kMaxClasses) + " classes (" +
                 std::to_string(items.size()) + ")");
  std::set<std::string> names;
  for (const YamlValue& item : items) spec.classes.push_back(read_class(item, names));
  top.finish();
  return spec;
}

}  // namespace

// Brute-force membership, the reference for the look-up tables.
bool ColorBox::contains(int h8, int s8, int i8) const {
  return hue_in(h8, hue_lo, hue_hi) && s8 >= sat_min && s8 <= sat_max && i8 >= int_lo &&
         i8 <= int_hi;
}

// Linear search: a colour file has at most 16 classes.
int ColorSpec::index_of(const std::string& name) const {
  for (size_t j = 0; j < classes.size(); ++j)
    if (classes[j].name == name) return static_cast<int>(j);
  return -1;
}

ColorSpec load_color_spec(const std::string& path) { return read_spec(YamlDocument::load(path)); }

ColorSpec parse_color_spec(const std::string& yaml_text, const std::string& file_name) {
  return read_spec(YamlDocument::parse(yaml_text, file_name));
}

// Table 1, linear between rows; +inf below the first row, the last value above the last.
double lambda_threshold(const std::vector<LambdaRow>& table, double n_pixels) {
  if (table.empty()) return 0.0;
  if (n_pixels < table.front().n_pixels) return std::numeric_limits<double>::infinity();
  for (size_t k = 1; k < table.size(); ++k) {
    const LambdaRow& lo = table[k - 1];
    const LambdaRow& hi = table[k];
    if (n_pixels <= hi.n_pixels) {
      const double t = (n_pixels - lo.n_pixels) / (hi.n_pixels - lo.n_pixels);
      return lo.min_lambda + t * (hi.min_lambda - lo.min_lambda);
    }
  }
  return table.back().min_lambda;
}

}  // namespace spotkick::vision
