#include "vision/calibrate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "common/error.hpp"
#include "vision/color_table.hpp"
#include "vision/hsi.hpp"

namespace spotkick::vision {

namespace {

using Histogram = std::array<long long, 256>;

// Interior pixels of label L (eroded by ERODE px).
cv::Mat interior(const cv::Mat& labels, int label, int erode) {
  cv::Mat mask = labels == label;
  if (erode > 0)
    cv::erode(mask, mask, cv::getStructuringElement(cv::MORPH_RECT, {2 * erode + 1, 2 * erode + 1}),
              {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
  return mask;
}

// Pixels of LABEL and every pixel within REACH of one (a square neighbourhood).
cv::Mat near_mask(const cv::Mat& labels, int label, int reach) {
  cv::Mat mask = labels == label;
  const int r = std::max(0, reach);
  cv::dilate(mask, mask, cv::getStructuringElement(cv::MORPH_RECT, {2 * r + 1, 2 * r + 1}),
             {-1, -1}, 1, cv::BORDER_CONSTANT, 0);
  return mask;
}

void check_sizes(const LabeledImage& im) {
  if (im.rgb.type() != CV_8UC3 || im.labels.type() != CV_8UC1 || im.rgb.size() != im.labels.size())
    throw InputError(im.name +
                     ": the image (8-bit RGB) and its labels (8-bit grey) must have "
                     "the same size");
}

// The smallest value v with at least SHARE of the histogram at or below it.
int quantile(const Histogram& h, double share) {
  long long total = 0;
  for (long long c : h) total += c;
  const double need = share * static_cast<double>(total);
  long long run = 0;
  for (int v = 0; v < 256; ++v) {
    run += h[static_cast<size_t>(v)];
    if (static_cast<double>(run) >= need) return v;
  }
  return 255;
}

// Length of the circular window [lo, lo + len) in hue bins.
struct HueWindow {
  int lo = 0, len = 256;
  bool contains(const HueWindow& o) const {
    const int start = ((o.lo - lo) % 256 + 256) % 256;
    return start + o.len <= len;
  }
};

// The shortest circular hue window holding at least SHARE of H and containing INSIDE (when
// given); ties go to the lowest start.
HueWindow hue_window(const Histogram& h, double share, const HueWindow* inside) {
  long long total = 0;
  for (long long c : h) total += c;
  const double need = share * static_cast<double>(total);
  HueWindow best;
  for (int len = 1; len <= 256; ++len) {
    for (int lo = 0; lo < 256; ++lo) {
      const HueWindow w{lo, len};
      if (inside && !w.contains(*inside)) continue;
      long long sum = 0;
      for (int k = 0; k < len; ++k) sum += h[static_cast<size_t>((lo + k) % 256)];
      if (static_cast<double>(sum) >= need) return w;
    }
  }
  return best;
}

// Formula (2)'s a that best splits the labelled pixels into chromatic and achromatic classes:
// each class's pixels weigh 1 / its count (a large field must not drown a ball), and a
// pixel is on the right side when s8 > floor(255 - a i8) matches its class's kind.
// SI[c] counts class c's labelled pixels by (s8, i8), at s8 * 256 + i8: each candidate a is
// judged on 65536 cells, not on millions of pixels.
double fit_a(const std::vector<std::vector<long long>>& si, const ColorSpec& base) {
  double best_a = base.a, best_err = std::numeric_limits<double>::infinity();
  std::vector<long long> total(si.size(), 0);
  for (size_t c = 0; c < si.size(); ++c)
    for (long long count : si[c]) total[c] += count;
  for (int k = 5; k <= 300; ++k) {
    const double a = 0.01 * k;
    double err = 0;
    for (size_t c = 0; c < si.size(); ++c) {
      if (total[c] == 0) continue;
      const bool chromatic = base.classes[c].kind == ColorKind::chromatic;
      long long wrong = 0;
      for (int sat = 0; sat < 256; ++sat)
        for (int in = 0; in < 256; ++in) {
          const long long count = si[c][static_cast<size_t>(sat * 256 + in)];
          if (count == 0) continue;
          const bool is_chromatic = sat > std::floor(255.0 - a * in);
          if (is_chromatic != chromatic) wrong += count;
        }
      err += static_cast<double>(wrong) / static_cast<double>(total[c]);
    }
    if (err < best_err - 1e-12) best_err = err, best_a = a;
  }
  return best_a;
}

// Every labelled pixel once: quantised colour and label (0: no class).
struct Sample {
  std::uint8_t h, s, i, label;
};

bool in_box(const ColorBox& b, ColorKind kind, const Sample& p) {
  if (p.i < b.int_lo || p.i > b.int_hi) return false;
  if (kind == ColorKind::achromatic) return p.s <= b.sat_max;
  if (p.s < b.sat_min) return false;
  return b.hue_lo <= b.hue_hi ? (p.h >= b.hue_lo && p.h <= b.hue_hi)
                              : (p.h >= b.hue_lo || p.h <= b.hue_hi);
}

// F-beta of a box for class LABEL: recall over its pixels, precision over everything the
// box takes (BETA < 1 weighs precision more).
double f_beta(double tp, double fp, double fn, double beta) {
  const double b2 = beta * beta;
  const double d = (1 + b2) * tp + b2 * fn + fp;
  return d > 0 ? (1 + b2) * tp / d : 0.0;
}

// Moves BOX's lower intensity and saturation bounds (the ones other classes and the
// background press against) one at a time to the value with the best F-beta, the other
// bounds held, twice over. The hue window stays the quantile one: hues of other objects
// are far apart, and mixed edge pixels are what its tails hold.
// Pixels whose label IGNORED marks count neither way (a class of the same colour).
void refine(ColorBox& box, ColorKind kind, int label, const std::vector<Sample>& all, double beta,
            const ColorBox* floor_box, const std::array<bool, 256>& ignored) {
  for (int round = 0; round < 2; ++round) {
    for (int dim = 0; dim < 2; ++dim) {  // 0: int_lo; 1: sat_min (chromatic) or sat_max
      std::array<double, 256> mine{}, other{};
      ColorBox open = box;
      if (dim == 0)
        open.int_lo = 0;
      else if (kind == ColorKind::chromatic)
        open.sat_min = 0;
      else
        open.sat_max = 255;
      for (const Sample& p : all) {
        if (ignored[p.label] || !in_box(open, kind, p)) continue;
        const int v = dim == 0 ? p.i : p.s;
        (p.label == label ? mine : other)[static_cast<size_t>(v)] += 1;
      }
      double total_mine = 0;
      for (double m : mine) total_mine += m;
      // Bound v keeps values >= v (int_lo, sat_min) or <= v (sat_max).
      const bool keep_above = !(dim == 1 && kind == ColorKind::achromatic);
      std::array<double, 257> cum_mine{}, cum_other{};  // sums over the kept side
      for (int v = 255; v >= 0; --v) {
        const auto k = static_cast<size_t>(v);
        cum_mine[k] = cum_mine[k + 1] + mine[k];
        cum_other[k] = cum_other[k + 1] + other[k];
      }
      int best = dim == 0 ? box.int_lo : keep_above ? box.sat_min : box.sat_max;
      double best_f = -1;
      for (int v = 0; v < 256; ++v) {
        double tp, fp;
        const auto k = static_cast<size_t>(v);
        if (keep_above) {
          tp = cum_mine[k], fp = cum_other[k];
        } else {
          tp = total_mine - cum_mine[k + 1], fp = cum_other[0] - cum_other[k + 1];
        }
        // The loose box must hold the strict one.
        if (floor_box) {
          const int limit = dim == 0     ? floor_box->int_lo
                            : keep_above ? floor_box->sat_min
                                         : floor_box->sat_max;
          if (keep_above ? v > limit : v < limit) continue;
        }
        const double f = f_beta(tp, fp, total_mine - tp, beta);
        if (f > best_f + 1e-12) best_f = f, best = v;
      }
      if (dim == 0)
        box.int_lo = best;
      else if (keep_above)
        box.sat_min = best;
      else
        box.sat_max = best;
    }
  }
}

}  // namespace

ColorSpec calibrate_colors(const ColorSpec& base, const std::vector<LabeledImage>& images,
                           const CalibrationOptions& o) {
  const HsiLut& lut = HsiLut::instance();
  const size_t n = base.classes.size();
  std::vector<Histogram> hue(n), sat(n), in(n);
  for (size_t c = 0; c < n; ++c) hue[c].fill(0), sat[c].fill(0), in[c].fill(0);
  // (s8, i8) counts per class, for a.
  std::vector<std::vector<long long>> si(n, std::vector<long long>(256 * 256, 0));
  std::vector<Sample> all;                   // every pixel, for the precision of the strict boxes
  std::vector<std::vector<Sample>> near(n);  // pixels near each class's, for the loose boxes
  for (const LabeledImage& im : images) {
    check_sizes(im);
    for (int y = 0; y < im.rgb.rows; ++y) {
      const unsigned char* p = im.rgb.ptr<unsigned char>(y);
      const unsigned char* l = im.labels.ptr<unsigned char>(y);
      for (int x = 0; x < im.rgb.cols; ++x) {
        const Hsi8 q = lut.quantize(p[3 * x], p[3 * x + 1], p[3 * x + 2]);
        all.push_back({q.h, q.s, q.i, l[x]});
      }
    }
    for (size_t c = 0; c < n; ++c) {
      const cv::Mat reach = near_mask(im.labels, static_cast<int>(c + 1), o.loose_reach_px);
      for (int y = 0; y < reach.rows; ++y) {
        const unsigned char* m = reach.ptr<unsigned char>(y);
        const Sample* row = all.data() + (all.size() - im.rgb.total()) +
                            static_cast<size_t>(y) * static_cast<size_t>(im.rgb.cols);
        for (int x = 0; x < reach.cols; ++x)
          if (m[x]) near[c].push_back(row[x]);
      }
      const cv::Mat mask = interior(im.labels, static_cast<int>(c + 1), o.erode_px);
      for (int y = 0; y < mask.rows; ++y) {
        const unsigned char* m = mask.ptr<unsigned char>(y);
        const unsigned char* p = im.rgb.ptr<unsigned char>(y);
        for (int x = 0; x < mask.cols; ++x) {
          if (!m[x]) continue;
          const Hsi8 q = lut.quantize(p[3 * x], p[3 * x + 1], p[3 * x + 2]);
          ++hue[c][q.h], ++sat[c][q.s], ++in[c][q.i];
          ++si[c][static_cast<size_t>(q.s) * 256 + q.i];
        }
      }
    }
  }
  for (const auto& [a, b] : o.same_colour)
    for (const std::string& name : {a, b})
      if (base.index_of(name) < 0)
        throw InputError("calibrate: same colour: no class '" + name + "' in the colour file");
  ColorSpec out = base;
  for (size_t c = 0; c < n; ++c)
    if (std::all_of(hue[c].begin(), hue[c].end(), [](long long k) { return k == 0; }))
      throw InputError("calibrate: no labelled pixel of class '" + base.classes[c].name +
                       "' (label " + std::to_string(c + 1) + ") in any image");
  if (o.fit_a) out.a = fit_a(si, base);
  const double strict_tail = 1.0 - o.strict_share, loose_tail = 1.0 - o.loose_share;
  for (size_t c = 0; c < n; ++c) {
    ColorClass& k = out.classes[c];
    k.strict = ColorBox{};
    k.loose = ColorBox{};
    k.strict.int_lo = quantile(in[c], strict_tail);
    k.loose.int_lo = std::min(k.strict.int_lo, quantile(in[c], loose_tail));
    if (k.kind == ColorKind::chromatic) {
      const HueWindow strict = hue_window(hue[c], o.strict_share, nullptr);
      const HueWindow loose = hue_window(hue[c], o.loose_share, &strict);
      k.strict.hue_lo = strict.lo;
      k.strict.hue_hi = (strict.lo + strict.len - 1) % 256;
      k.loose.hue_lo = loose.lo;
      k.loose.hue_hi = (loose.lo + loose.len - 1) % 256;
      if (loose.len == 256) k.loose.hue_lo = 0, k.loose.hue_hi = 255;
      if (strict.len == 256) k.strict.hue_lo = 0, k.strict.hue_hi = 255;
      k.strict.sat_min = quantile(sat[c], strict_tail);
      k.loose.sat_min = std::min(k.strict.sat_min, quantile(sat[c], loose_tail));
    } else {
      k.strict.sat_max = quantile(sat[c], o.strict_share);
      k.loose.sat_max = std::max(k.strict.sat_max, quantile(sat[c], o.loose_share));
    }
    // Only pixels on the kind's side of formula (2) can be classified as this class.
    const bool chromatic = k.kind == ColorKind::chromatic;
    const auto on_side = [&](const std::vector<Sample>& from) {
      std::vector<Sample> kept;
      kept.reserve(from.size());
      for (const Sample& p : from)
        if ((p.s > std::floor(255.0 - out.a * p.i)) == chromatic) kept.push_back(p);
      return kept;
    };
    const int label = static_cast<int>(c + 1);
    if (o.refine) {
      std::array<bool, 256> ignored{};
      for (const auto& [a, b] : o.same_colour) {
        if (a == k.name) ignored[static_cast<size_t>(base.index_of(b) + 1)] = true;
        if (b == k.name) ignored[static_cast<size_t>(base.index_of(a) + 1)] = true;
      }
      refine(k.strict, k.kind, label, on_side(all), 0.5, nullptr, ignored);
      refine(k.loose, k.kind, label, on_side(near[c]), 1.0, &k.strict, ignored);
    }
  }
  return out;
}

std::vector<ClassQuality> evaluate_colors(const ColorSpec& spec,
                                          const std::vector<LabeledImage>& images, int erode_px,
                                          int loose_reach_px) {
  const ColorTable table(spec);
  const size_t n = spec.classes.size();
  std::vector<ClassQuality> q(n);
  std::vector<long long> strict_hit(n, 0), loose_hit(n, 0), strict_all(n, 0), loose_all(n, 0),
      strict_right(n, 0), loose_right(n, 0);
  cv::Mat masks;
  for (const LabeledImage& im : images) {
    check_sizes(im);
    table.classify_image(im.rgb, masks);
    for (size_t c = 0; c < n; ++c) {
      const std::uint32_t sb = 1u << c, lb = 1u << (c + 16);
      const cv::Mat inner = interior(im.labels, static_cast<int>(c + 1), erode_px);
      const cv::Mat reach = near_mask(im.labels, static_cast<int>(c + 1), loose_reach_px);
      for (int y = 0; y < masks.rows; ++y) {
        const std::int32_t* m = masks.ptr<std::int32_t>(y);
        const unsigned char* l = im.labels.ptr<unsigned char>(y);
        const unsigned char* i = inner.ptr<unsigned char>(y);
        const unsigned char* near = reach.ptr<unsigned char>(y);
        for (int x = 0; x < masks.cols; ++x) {
          const auto bits = static_cast<std::uint32_t>(m[x]);
          const bool mine = l[x] == c + 1;
          if (i[x]) {
            ++q[c].pixels;
            strict_hit[c] += (bits & sb) != 0;
            loose_hit[c] += (bits & lb) != 0;
          }
          if (bits & sb) ++strict_all[c], strict_right[c] += mine;
          if ((bits & lb) && near[x]) ++loose_all[c], loose_right[c] += mine;
        }
      }
    }
  }
  const auto ratio = [](long long a, long long b) {
    return b > 0 ? static_cast<double>(a) / static_cast<double>(b) : 0.0;
  };
  for (size_t c = 0; c < n; ++c) {
    q[c].name = spec.classes[c].name;
    q[c].strict_recall = ratio(strict_hit[c], q[c].pixels);
    q[c].loose_recall = ratio(loose_hit[c], q[c].pixels);
    q[c].strict_precision = ratio(strict_right[c], strict_all[c]);
    q[c].loose_precision = ratio(loose_right[c], loose_all[c]);
  }
  return q;
}

std::string color_spec_yaml(const ColorSpec& spec, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", spec.a);
  out << "a: " << buf << "                     # formula (2)\n";
  out << "lambda_table: [";
  for (size_t i = 0; i < spec.lambda_table.size(); ++i) {
    if (i) out << ", ";
    out << "[" << spec.lambda_table[i].n_pixels << ", " << spec.lambda_table[i].min_lambda << "]";
  }
  out << "]\nclasses:\n";
  const auto box = [](const ColorBox& b, ColorKind kind) {
    std::ostringstream s;
    if (kind == ColorKind::chromatic)
      s << "{hue: [" << b.hue_lo << ", " << b.hue_hi << "], sat_min: " << b.sat_min << ", int: ["
        << b.int_lo << ", " << b.int_hi << "]}";
    else
      s << "{int: [" << b.int_lo << ", " << b.int_hi << "], sat_max: " << b.sat_max << "}";
    return s.str();
  };
  for (const ColorClass& c : spec.classes) {
    out << "  - name: " << c.name << "\n";
    out << "    kind: " << (c.kind == ColorKind::chromatic ? "chromatic" : "achromatic") << "\n";
    out << "    strict: " << box(c.strict, c.kind) << "\n";
    out << "    loose:  " << box(c.loose, c.kind) << "\n";
  }
  return out.str();
}

}  // namespace spotkick::vision
