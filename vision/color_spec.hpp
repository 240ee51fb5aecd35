// The colour file (assets/colors/*.yaml, docs/design.md, Colour files): formula (2)'s `a`, the
// lambda table (the paper's Table 1) and up to 16 colour classes, each with a strict box (Thl,
// where regions start) and a loose box (Thh, over which they grow). Bounds are inclusive, in the
// quantised units of hsi.hpp; a hue interval with lo > hi wraps through 0.
#pragma once

#include <string>
#include <vector>

namespace spotkick::vision {

constexpr int kMaxClasses = 16;

enum class ColorKind { chromatic, achromatic };

/// One box in quantised HSI. Chromatic classes use hue, sat_min and intensity;
/// achromatic classes use intensity and sat_max.
struct ColorBox {
  int hue_lo = 0;     ///< 1/256 turn
  int hue_hi = 255;   ///< 1/256 turn (lo > hi wraps through 0)
  int sat_min = 0;    ///< 0..255
  int sat_max = 255;  ///< 0..255
  int int_lo = 0;     ///< 0..255
  int int_hi = 255;   ///< 0..255

  /// Whether a quantised pixel lies in the box (brute-force definition).
  bool contains(int h8, int s8, int i8) const;
};

struct ColorClass {
  std::string name;
  ColorKind kind = ColorKind::chromatic;
  ColorBox strict;  ///< Thl
  ColorBox loose;   ///< Thh; contains strict
};

/// A row of Table 1: regions of N_Thh pixels need lambda >= min_lambda.
struct LambdaRow {
  double n_pixels = 0;    ///< N_Thh
  double min_lambda = 0;  ///< required N_Thl / N_Thh
};

struct ColorSpec {
  double a = 0.5;                       ///< formula (2), empirical
  std::vector<LambdaRow> lambda_table;  ///< ascending n_pixels
  std::vector<ColorClass> classes;      ///< at most kMaxClasses, in file order

  /// Index of the class called NAME, or -1.
  int index_of(const std::string& name) const;
};

/// Loads and validates a colour file; throws InputError naming file, line and key.
ColorSpec load_color_spec(const std::string& path);
/// Same, from text (tests, fuzzers); FILE_NAME is used in messages.
ColorSpec parse_color_spec(const std::string& yaml_text, const std::string& file_name);

/// Table 1 lookup: linear between adjacent rows, the last row's value above it;
/// returns +infinity below the first row (such regions are dropped).
double lambda_threshold(const std::vector<LambdaRow>& table, double n_pixels);

}  // namespace spotkick::vision
