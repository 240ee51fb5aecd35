// One raster pass over the class masks: per row and class, runs of loose pixels (with their
// strict counts) are cut where a bit changes, linked to the 8-connected runs of the row
// above by union-find, and their statistics are summed per root at the end. No recursion,
// no second image pass, memory proportional to the number of runs. Rows arrive as segments
// of equal masks, so the work per row grows with the number of mask changes, not pixels.
#include "vision/seed_fill.hpp"

#include <algorithm>

#include "common/error.hpp"

namespace spotkick::vision {

namespace {

struct Stats {
  std::int64_t n = 0, strict = 0;
  std::int64_t sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Sum of k^2 for k = 0..n (0 for n < 0).
std::int64_t sum_squares(std::int64_t n) { return n < 0 ? 0 : n * (n + 1) * (2 * n + 1) / 6; }

}  // namespace

SeedFill::SeedFill(const ColorSpec& spec, int width) : spec_(spec), width_(width) {
  const int n_classes = std::min<int>(static_cast<int>(spec.classes.size()), kMaxClasses);
  class_bits_ = n_classes >= 16 ? 0xFFFFu : ((1u << n_classes) - 1u);
  rows_.resize(n_classes);
  runs_.reserve(4096);
}

// Root of run I, halving the path on the way.
int SeedFill::find_root(int i) {
  while (runs_[i].parent != i) {
    runs_[i].parent = runs_[runs_[i].parent].parent;
    i = runs_[i].parent;
  }
  return i;
}

// Joins two sets; the smaller index (earlier in raster order) stays the root.
void SeedFill::unite(int a, int b) {
  a = find_root(a);
  b = find_root(b);
  if (a == b) return;
  if (a < b)
    runs_[b].parent = a;
  else
    runs_[a].parent = b;
}

// Ends the run of class C on the current row at XE and links it to the row above.
void SeedFill::close_run(int c, int xe) {
  ClassRows& rows = rows_[c];
  Run run;
  run.y = y_;
  run.xs = rows.loose_start;
  run.xe = xe;
  run.cls = c;
  run.strict = rows.strict_count;
  run.parent = static_cast<int>(runs_.size());
  runs_.push_back(run);
  const int idx = run.parent;
  // 8-connectivity: a run above touches when it overlaps [xs - 1, xe + 1].
  while (rows.next_prev < rows.prev.size() && runs_[rows.prev[rows.next_prev]].xe < run.xs - 1)
    ++rows.next_prev;
  for (size_t q = rows.next_prev; q < rows.prev.size() && runs_[rows.prev[q]].xs <= xe + 1; ++q)
    unite(idx, rows.prev[q]);
  rows.cur.push_back(idx);
}

// Walks the mask changes of one row; a blank sentinel at x = width ends every run.
void SeedFill::add_row(const MaskSegment* segments, size_t n) {
  for (ClassRows& r : rows_) {
    std::swap(r.prev, r.cur);
    r.cur.clear();
    r.next_prev = 0;
  }
  std::uint32_t prev_loose = 0, prev_strict = 0;
  for (size_t k = 0; k <= n; ++k) {
    const int x = k < n ? segments[k].x : width_;
    const std::uint32_t m = k < n ? segments[k].mask : 0u;
    const std::uint32_t loose = (m >> 16) & class_bits_;
    const std::uint32_t strict = m & loose;
    if (loose == prev_loose && strict == prev_strict) continue;
    // Order matters: a run that starts here resets its strict count before strict runs
    // start, and strict runs that end here are counted before their loose run closes.
    for (std::uint32_t d = loose & ~prev_loose; d; d &= d - 1) {
      ClassRows& r = rows_[__builtin_ctz(d)];
      r.loose_start = x;
      r.strict_count = 0;
    }
    for (std::uint32_t d = strict ^ prev_strict; d; d &= d - 1) {
      const int c = __builtin_ctz(d);
      if (strict & (1u << c))
        rows_[c].strict_start = x;
      else
        rows_[c].strict_count += x - rows_[c].strict_start;
    }
    for (std::uint32_t d = prev_loose & ~loose; d; d &= d - 1) close_run(__builtin_ctz(d), x - 1);
    prev_loose = loose;
    prev_strict = strict;
  }
  ++y_;
}

// Sums run statistics into their roots; regions in class order, then by first pixel.
std::vector<Region> SeedFill::finish() {
  std::vector<Stats> stats(runs_.size());
  for (size_t i = 0; i < runs_.size(); ++i) {
    const Run& run = runs_[i];
    Stats& s = stats[find_root(static_cast<int>(i))];
    const std::int64_t len = run.xe - run.xs + 1;
    const std::int64_t sx = (static_cast<std::int64_t>(run.xs) + run.xe) * len / 2;
    const std::int64_t y = run.y;
    if (s.n == 0) {
      s.x0 = run.xs;
      s.x1 = run.xe;
      s.y0 = run.y;
      s.y1 = run.y;
    } else {
      s.x0 = std::min(s.x0, run.xs);
      s.x1 = std::max(s.x1, run.xe);
      s.y0 = std::min(s.y0, run.y);
      s.y1 = std::max(s.y1, run.y);
    }
    s.n += len;
    s.strict += run.strict;
    s.sx += sx;
    s.sy += len * y;
    s.sxx += sum_squares(run.xe) - sum_squares(run.xs - 1);
    s.syy += len * y * y;
    s.sxy += y * sx;
  }

  std::vector<Region> regions;
  for (size_t i = 0; i < runs_.size(); ++i) {
    if (runs_[i].parent != static_cast<int>(i) || stats[i].strict == 0) continue;
    const Stats& s = stats[i];
    Region reg;
    reg.class_index = runs_[i].cls;
    reg.n_loose = static_cast<int>(s.n);
    reg.n_strict = static_cast<int>(s.strict);
    reg.lambda = static_cast<double>(s.strict) / static_cast<double>(s.n);
    reg.kept = reg.lambda >= lambda_threshold(spec_.lambda_table, s.n);
    reg.x0 = s.x0;
    reg.y0 = s.y0;
    reg.x1 = s.x1;
    reg.y1 = s.y1;
    const double n = static_cast<double>(s.n);
    reg.cx = s.sx / n;
    reg.cy = s.sy / n;
    reg.mu20 = (s.sxx - s.sx * reg.cx) / n;
    reg.mu02 = (s.syy - s.sy * reg.cy) / n;
    reg.mu11 = (s.sxy - s.sx * reg.cy) / n;
    reg.first_x = runs_[i].xs;
    reg.first_y = runs_[i].y;
    regions.push_back(reg);
  }
  // Roots are already in raster order of their first pixel; order by class, keeping that.
  std::stable_sort(regions.begin(), regions.end(),
                   [](const Region& a, const Region& b) { return a.class_index < b.class_index; });
  return regions;
}

// Each row cut into runs of equal masks, then the streaming seed fill.
std::vector<Region> seed_fill(const cv::Mat& masks, const ColorSpec& spec) {
  if (masks.type() != CV_32SC1) throw InputError("seed_fill: expected a CV_32SC1 mask image");
  SeedFill fill(spec, masks.cols);
  std::vector<MaskSegment> segments;
  segments.reserve(256);
  for (int y = 0; y < masks.rows; ++y) {
    const std::uint32_t* row = masks.ptr<std::uint32_t>(y);
    segments.clear();
    for (int x = 0; x < masks.cols; ++x)
      if (x == 0 || row[x] != row[x - 1]) segments.push_back({x, row[x]});
    fill.add_row(segments.data(), segments.size());
  }
  return fill.finish();
}

}  // namespace spotkick::vision
