// One raster pass over the class masks: per row and class, runs of loose pixels (with their
// strict counts) are cut where a bit changes, linked to the 8-connected runs of the row
// above by union-find, and their statistics are summed per root at the end. No recursion,
// no second image pass, memory proportional to the number of runs.
#include "vision/seed_fill.hpp"

#include <algorithm>
#include <cstdint>

#include "common/error.hpp"

namespace spotkick::vision {

namespace {

struct Run {
  int y = 0, xs = 0, xe = 0;  // inclusive
  int cls = 0;
  int strict = 0;
  int parent = 0;
};

struct Stats {
  std::int64_t n = 0, strict = 0;
  std::int64_t sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

// Sum of k^2 for k = 0..n (0 for n < 0).
std::int64_t sum_squares(std::int64_t n) { return n < 0 ? 0 : n * (n + 1) * (2 * n + 1) / 6; }

// Root of run I, halving the path on the way.
int find_root(std::vector<Run>& runs, int i) {
  while (runs[i].parent != i) {
    runs[i].parent = runs[runs[i].parent].parent;
    i = runs[i].parent;
  }
  return i;
}

// Joins two sets; the smaller index (earlier in raster order) stays the root.
void unite(std::vector<Run>& runs, int a, int b) {
  a = find_root(runs, a);
  b = find_root(runs, b);
  if (a == b) return;
  if (a < b) runs[b].parent = a; else runs[a].parent = b;
}

// Per-class bookkeeping of the row above and the current row.
struct ClassRows {
  std::vector<int> prev, cur;  // run indices, ascending x
  size_t next_prev = 0;        // first run of `prev` that may still touch a new run
  int loose_start = 0, strict_start = 0, strict_count = 0;
};

// Ends the run of class C on row Y over [xs, xe] and links it to the row above.
void close_run(std::vector<Run>& runs, ClassRows& rows, int c, int y, int xe) {
  Run run;
  run.y = y;
  run.xs = rows.loose_start;
  run.xe = xe;
  run.cls = c;
  run.strict = rows.strict_count;
  run.parent = static_cast<int>(runs.size());
  runs.push_back(run);
  const int idx = run.parent;
  // 8-connectivity: a run above touches when it overlaps [xs - 1, xe + 1].
  while (rows.next_prev < rows.prev.size() && runs[rows.prev[rows.next_prev]].xe < run.xs - 1)
    ++rows.next_prev;
  for (size_t q = rows.next_prev; q < rows.prev.size() && runs[rows.prev[q]].xs <= xe + 1; ++q)
    unite(runs, idx, rows.prev[q]);
  rows.cur.push_back(idx);
}

}  // namespace

// See the file comment; regions come out in class order, then by first pixel.
std::vector<Region> seed_fill(const cv::Mat& masks, const ColorSpec& spec) {
  if (masks.type() != CV_32SC1) throw InputError("seed_fill: expected a CV_32SC1 mask image");
  const int n_classes = std::min<int>(static_cast<int>(spec.classes.size()), kMaxClasses);
  const std::uint32_t class_bits = n_classes >= 16 ? 0xFFFFu : ((1u << n_classes) - 1u);
  std::vector<ClassRows> rows(n_classes);
  std::vector<Run> runs;
  runs.reserve(4096);

  for (int y = 0; y < masks.rows; ++y) {
    const std::uint32_t* row = masks.ptr<std::uint32_t>(y);
    for (ClassRows& r : rows) {
      std::swap(r.prev, r.cur);
      r.cur.clear();
      r.next_prev = 0;
    }
    std::uint32_t prev_loose = 0, prev_strict = 0;
    for (int x = 0; x <= masks.cols; ++x) {
      const std::uint32_t m = x < masks.cols ? row[x] : 0u;  // a blank sentinel ends every run
      const std::uint32_t loose = (m >> 16) & class_bits;
      const std::uint32_t strict = m & loose;
      if (loose == prev_loose && strict == prev_strict) continue;
      // Order matters: a run that starts here resets its strict count before strict runs
      // start, and strict runs that end here are counted before their loose run closes.
      for (std::uint32_t d = loose & ~prev_loose; d; d &= d - 1) {
        ClassRows& r = rows[__builtin_ctz(d)];
        r.loose_start = x;
        r.strict_count = 0;
      }
      for (std::uint32_t d = strict ^ prev_strict; d; d &= d - 1) {
        const int c = __builtin_ctz(d);
        if (strict & (1u << c)) rows[c].strict_start = x;
        else rows[c].strict_count += x - rows[c].strict_start;
      }
      for (std::uint32_t d = prev_loose & ~loose; d; d &= d - 1) {
        const int c = __builtin_ctz(d);
        close_run(runs, rows[c], c, y, x - 1);
      }
      prev_loose = loose;
      prev_strict = strict;
    }
  }

  // Sum run statistics into their roots.
  std::vector<Stats> stats(runs.size());
  for (size_t i = 0; i < runs.size(); ++i) {
    const Run& run = runs[i];
    Stats& s = stats[find_root(runs, static_cast<int>(i))];
    const std::int64_t len = run.xe - run.xs + 1;
    const std::int64_t sx = (static_cast<std::int64_t>(run.xs) + run.xe) * len / 2;
    const std::int64_t y = run.y;
    if (s.n == 0) {
      s.x0 = run.xs; s.x1 = run.xe; s.y0 = run.y; s.y1 = run.y;
    } else {
      s.x0 = std::min(s.x0, run.xs); s.x1 = std::max(s.x1, run.xe);
      s.y0 = std::min(s.y0, run.y); s.y1 = std::max(s.y1, run.y);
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
  for (size_t i = 0; i < runs.size(); ++i) {
    if (runs[i].parent != static_cast<int>(i) || stats[i].strict == 0) continue;
    const Stats& s = stats[i];
    Region reg;
    reg.class_index = runs[i].cls;
    reg.n_loose = static_cast<int>(s.n);
    reg.n_strict = static_cast<int>(s.strict);
    reg.lambda = static_cast<double>(s.strict) / static_cast<double>(s.n);
    reg.kept = reg.lambda >= lambda_threshold(spec.lambda_table, s.n);
    reg.x0 = s.x0; reg.y0 = s.y0; reg.x1 = s.x1; reg.y1 = s.y1;
    const double n = static_cast<double>(s.n);
    reg.cx = s.sx / n;
    reg.cy = s.sy / n;
    reg.mu20 = (s.sxx - s.sx * reg.cx) / n;
    reg.mu02 = (s.syy - s.sy * reg.cy) / n;
    reg.mu11 = (s.sxy - s.sx * reg.cy) / n;
    reg.first_x = runs[i].xs;
    reg.first_y = runs[i].y;
    regions.push_back(reg);
  }
  // Roots are already in raster order of their first pixel; order by class, keeping that.
  std::stable_sort(regions.begin(), regions.end(),
                   [](const Region& a, const Region& b) { return a.class_index < b.class_index; });
  return regions;
}

}  // namespace spotkick::vision
