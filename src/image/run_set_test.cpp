#include "image/run_set_test.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "math/rng.h"

namespace ps {

namespace {

constexpr uint64_t kSplitSeed = 0x72756e73'706c6974ULL;  // "runsplit"
// The observed T reached by a split a relative 1e-12 short of it (the same
// T summed in another order), as math/wild_bootstrap.cpp.
constexpr double kTieMargin = 1 - 1e-12;
struct SideMoments {
  double mean = 0, variance = 0;  // over the side's runs; variance unbiased
};

SideMoments moments(const std::vector<double>& values, const std::vector<int>& runs) {
  SideMoments m;
  for (int r : runs) m.mean += values[size_t(r)];
  m.mean /= double(runs.size());
  for (int r : runs) m.variance += (values[size_t(r)] - m.mean) * (values[size_t(r)] - m.mean);
  m.variance /= double(runs.size() - 1);
  return m;
}

// One entry: its value in every run (runs 0..K-1 are A, K..2K-1 B) and
// the scale of a difference of two side means, s sqrt(2 / K), s^2 the
// variance over all 2K runs (the same for every split).
struct Entry {
  std::vector<double> values;
  double scale = 0;
};

double side_mean(const std::vector<double>& values, const std::vector<int>& runs) {
  double sum = 0;
  for (int r : runs) sum += values[size_t(r)];
  return sum / double(runs.size());
}

struct LargestZ {
  double z = 0;
  size_t entry = 0;
};

LargestZ largest_z(const std::vector<Entry>& entries, const std::vector<int>& a, const std::vector<int>& b) {
  LargestZ best;
  for (size_t e = 0; e < entries.size(); ++e) {
    const double z = std::abs(side_mean(entries[e].values, b) - side_mean(entries[e].values, a)) / entries[e].scale;
    if (z > best.z) best = {z, e};
  }
  return best;
}

// The runs of side B: those of 0..n-1 not in a (a sorted).
std::vector<int> complement(const std::vector<int>& a, int n) {
  std::vector<int> b;
  size_t k = 0;
  for (int r = 0; r < n; ++r) {
    if (k < a.size() && a[k] == r) ++k;
    else b.push_back(r);
  }
  return b;
}

// The next K-subset of 0..n-1 in lexicographic order; false after the last.
bool next_subset(std::vector<int>& c, int n) {
  const int k = int(c.size());
  int i = k - 1;
  while (i >= 0 && c[size_t(i)] == n - k + i) --i;
  if (i < 0) return false;
  ++c[size_t(i)];
  for (int j = i + 1; j < k; ++j) c[size_t(j)] = c[size_t(j - 1)] + 1;
  return true;
}

// Uniform in [0, bound): pcg32_boundedrand_r of pcg-c-basic (rejection of
// the 2^32 mod bound lowest outputs).
uint32_t bounded(Rng& rng, uint32_t bound) {
  const uint32_t threshold = (0u - bound) % bound;
  for (;;) {
    const uint32_t r = rng.next_u32();
    if (r >= threshold) return r % bound;
  }
}

// Side A of one random split: the first K of a Fisher-Yates shuffle of
// 0..n-1 (i from n-1 down to 1, swap with bounded(i + 1)), sorted.
std::vector<int> random_side(Rng& rng, int n, int k) {
  std::vector<int> order(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) order[size_t(i)] = i;
  for (int i = n - 1; i > 0; --i) std::swap(order[size_t(i)], order[bounded(rng, uint32_t(i + 1))]);
  std::vector<int> a(order.begin(), order.begin() + k);
  std::sort(a.begin(), a.end());
  return a;
}

double region_mean(const Image& image, const ImageRegion& r, int channel) {
  double sum = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) sum += image.pixel(x, y)[channel];
  return sum / (double(r.x1 - r.x0) * double(r.y1 - r.y0));
}

double image_mean(const Image& image) {
  double sum = 0;
  for (float v : image.rgb) sum += v;
  return sum / double(image.rgb.size());
}

// Mean and standard error over a side's runs of each run's image mean.
void whole_image_mean(const std::vector<const Image*>& runs, double* mean, double* se) {
  std::vector<double> values;
  std::vector<int> all;
  for (const Image* r : runs) {
    all.push_back(int(values.size()));
    values.push_back(image_mean(*r));
  }
  const SideMoments m = moments(values, all);
  *mean = m.mean;
  *se = std::sqrt(m.variance / double(runs.size()));
}

}  // namespace

std::vector<ImageRegion> test_regions(int width, int height) {
  std::vector<ImageRegion> regions = {{0, width, 0, height}};
  for (int j = 0; j < kRegionGrid; ++j) {
    for (int i = 0; i < kRegionGrid; ++i) {
      const ImageRegion r{int(int64_t(width) * i / kRegionGrid), int(int64_t(width) * (i + 1) / kRegionGrid),
                          int(int64_t(height) * j / kRegionGrid), int(int64_t(height) * (j + 1) / kRegionGrid)};
      if (r.x1 > r.x0 && r.y1 > r.y0) regions.push_back(r);
    }
  }
  return regions;
}

int64_t label_splits(int runs_per_side) {
  // C(2K, K) = prod_{i=1..K} (K + i) / i: after step i, c = C(K + i, i).
  // c (K + i) / i with i's common factor with c taken out of c first, so
  // that the product passes INT64_MAX only when the result does.
  int64_t c = 1;
  for (int64_t i = 1; i <= runs_per_side; ++i) {
    const int64_t g = std::gcd(c, i), factor = (runs_per_side + i) / (i / g);
    if (c / g > std::numeric_limits<int64_t>::max() / factor) return std::numeric_limits<int64_t>::max();
    c = c / g * factor;
  }
  return c;
}

double smallest_p_value(int runs_per_side) { return 2.0 / double(label_splits(runs_per_side)); }

Image mean_of_runs(const std::vector<const Image*>& runs) {
  if (runs.empty()) throw std::invalid_argument("mean_of_runs: no runs");
  Image mean(runs[0]->width, runs[0]->height);
  for (size_t i = 0; i < mean.rgb.size(); ++i) {
    double sum = 0;
    for (const Image* r : runs) sum += r->rgb[i];
    mean.rgb[i] = float(sum / double(runs.size()));
  }
  return mean;
}

RunSetTest run_set_test(const std::vector<const Image*>& a, const std::vector<const Image*>& b) {
  const int k = int(a.size());
  if (k < kMinimumRunsPerSide || b.size() != a.size())
    throw std::invalid_argument("run_set_test: needs the same number of runs on each side, at least " +
                                std::to_string(kMinimumRunsPerSide));
  std::vector<const Image*> runs = a;
  runs.insert(runs.end(), b.begin(), b.end());
  for (const Image* r : runs)
    if (r->width != a[0]->width || r->height != a[0]->height)
      throw std::invalid_argument("run_set_test: the runs differ in size");
  const int n = 2 * k;

  RunSetTest result;
  result.runs_per_side = k;
  whole_image_mean(a, &result.mean_a, &result.mean_a_se);
  whole_image_mean(b, &result.mean_b, &result.mean_b_se);

  std::vector<int> every_run(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) every_run[size_t(i)] = i;
  std::vector<Entry> entries;
  std::vector<std::pair<ImageRegion, int>> labels;
  for (const ImageRegion& region : test_regions(a[0]->width, a[0]->height)) {
    for (int c = 0; c < 3; ++c) {
      Entry e;
      for (const Image* r : runs) e.values.push_back(region_mean(*r, region, c));
      // s = 0: the same value in every run, which no split can move.
      const double s2 = moments(e.values, every_run).variance;
      if (!(s2 > 0)) {
        ++result.constant_entries;
        continue;
      }
      e.scale = std::sqrt(s2 * 2 / double(k));
      entries.push_back(std::move(e));
      labels.push_back({region, c});
    }
  }
  result.entries = int(entries.size());

  std::vector<int> side_a(every_run.begin(), every_run.begin() + k);
  const LargestZ observed = largest_z(entries, side_a, complement(side_a, n));
  result.z_max = observed.z;
  if (!entries.empty()) {
    result.z_max_region = labels[observed.entry].first;
    result.z_max_channel = labels[observed.entry].second;
  }
  const double reach = observed.z * kTieMargin;
  const int64_t all_splits = label_splits(k);
  int64_t hits = 0;
  if (all_splits <= kMaxEnumeratedSplits) {
    result.splits = all_splits;
    do {
      hits += largest_z(entries, side_a, complement(side_a, n)).z >= reach;
    } while (next_subset(side_a, n));
    result.p_value = double(hits) / double(all_splits);
  } else {
    result.enumerated = false;
    result.splits = kSplitDraws;
    Rng rng(kSplitSeed, 0);
    for (int draw = 0; draw < kSplitDraws; ++draw) {
      const std::vector<int> drawn = random_side(rng, n, k);
      hits += largest_z(entries, drawn, complement(drawn, n)).z >= reach;
    }
    result.p_value = double(hits + 1) / double(kSplitDraws + 1);
  }
  return result;
}

}  // namespace ps
