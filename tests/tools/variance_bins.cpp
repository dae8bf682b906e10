// variance_bins: the per-pixel variance over seeds of several methods'
// images, over the whole image and over pixels binned by maps (issue 27,
// tests/experiments/variance_mechanism.sh; notes/results.md, "The mechanism
// at equal iterations").
//
//   variance_bins [--bins N] [--bootstrap B] [--reference REF.exr]
//                 [--map NAME MAP.exr [--edges E1,E2,...]]...
//                 [--share NAME THRESHOLD MAP.exr... [--edges ...]]...
//                 --method NAME IMAGE.exr... [--method NAME IMAGE.exr...]...
//
// Every IMAGE of a method is one seed; all images and maps have one size.
// A pixel's value is the mean of its three channels, and its variance the
// mean over the channels of the sample variance over seeds (denominator
// seeds - 1), so that the image's mean variance is the noise part of the
// mean squared error that `compare`'s RMSE measures (over every pixel and
// channel). Bins:
// - map "image", bin "all": every pixel;
// - --map NAME MAP.exr: the pixels where MAP (its R channel) is above 0
//   (ours' dumps: 0 where a pixel had no hit point), in N quantile bins of
//   MAP's value (edges at the quantiles k/N, equal edges merged, so a map
//   with ties has fewer bins) or at the given --edges (bin j: E_j <= v <
//   E_j+1);
// - --share NAME THRESHOLD MAP.exr...: per pixel, the share of the MAPs
//   whose value exceeds THRESHOLD, at the pixels where the first MAP is
//   above 0 (e.g. in how many seeds ours' scale map magnified the pixel).
// One CSV row per (map, bin, method) on stdout:
//   map,bin,lo,hi,pixels,method,seeds,mean,variance,variance_lo,variance_hi,
//   ratio,ratio_lo,ratio_hi,variance_share,ref_mean,bias,bias_lo,bias_hi,
//   bias_sq,ref_noise_sq,mse,mse_lo,mse_hi
// lo, hi: the map's smallest and largest value in the bin; mean: the mean
// value over pixels and seeds; ratio: variance over the first method's;
// variance_share: the bin's share of the method's variance summed over the
// image; _lo and _hi: the 2.5 and 97.5 % points of a bootstrap over seeds
// (B resamples, each method's seeds drawn with replacement, a fixed
// generator; a resample's variance is scaled by seeds / (seeds - 1), the
// mean loss of a variance over seeds drawn with replacement; "-" with B =
// 0). With --reference: ref_mean its mean over the
// bin; bias: the method's mean over the bin over ref_mean, minus 1; bias_sq:
// the mean over pixels and channels of (mean over seeds - reference)^2
// minus variance / seeds (the seeds' mean is noisy too), which still holds
// the reference's own noise: ref_noise_sq, the mean of its sigma layer
// squared ("-" without one); mse: the mean over pixels, channels and seeds
// of (image - reference)^2. Without --reference these are "-".
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "image/exr_io.h"
#include "util/error.h"

namespace {

struct Method {
  std::string name;
  std::vector<ps::Image> seeds;
};

// One way to bin the pixels: bin[p] is pixel p's bin, -1 for none.
struct Binning {
  std::string name;
  std::vector<double> value;
  std::vector<int> bin;
  std::vector<double> edges;  // between bins, increasing
  int bins = 1;
};

// The bins' edges at the quantiles k / n of the values of the binned pixels,
// equal edges merged.
std::vector<double> quantile_edges(std::vector<double> values, int n) {
  std::sort(values.begin(), values.end());
  std::vector<double> edges;
  for (int k = 1; k < n && !values.empty(); ++k) {
    const double e = values[size_t(double(k) * double(values.size()) / double(n))];
    if (e > values.front() && (edges.empty() || e > edges.back())) edges.push_back(e);
  }
  return edges;
}

void assign_bins(Binning* b, const std::vector<bool>& in, int quantile_bins) {
  if (b->edges.empty()) {
    std::vector<double> v;
    for (size_t p = 0; p < in.size(); ++p)
      if (in[p]) v.push_back(b->value[p]);
    b->edges = quantile_edges(v, quantile_bins);
  }
  b->bins = int(b->edges.size()) + 1;
  b->bin.assign(in.size(), -1);
  for (size_t p = 0; p < in.size(); ++p)
    if (in[p]) b->bin[p] = int(std::upper_bound(b->edges.begin(), b->edges.end(), b->value[p]) - b->edges.begin());
}

std::vector<double> parse_edges(const std::string& text) {
  std::vector<double> edges;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    char* end = nullptr;
    const double e = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(e) || (!edges.empty() && !(e > edges.back())))
      throw ps::InputError("--edges '" + text + "': increasing finite numbers separated by commas");
    edges.push_back(e);
    start = comma + 1;
  }
  return edges;
}

// Per-bin sums of one method's per-pixel statistics for one choice of seeds.
struct BinSums {
  std::vector<double> variance, mean, sq_bias;  // summed over the bin's pixels
};

// The per-pixel mean and variance over the chosen seeds, summed into each
// bin of each binning (index 0: the whole image).
std::vector<BinSums> bin_sums(const Method& m, const std::vector<int>& pick, const std::vector<Binning>& binnings,
                              const ps::Image* ref) {
  std::vector<BinSums> out(binnings.size());
  for (size_t k = 0; k < binnings.size(); ++k) {
    out[k].variance.assign(size_t(binnings[k].bins), 0.0);
    out[k].mean.assign(size_t(binnings[k].bins), 0.0);
    out[k].sq_bias.assign(size_t(binnings[k].bins), 0.0);
  }
  const size_t pixels = binnings[0].bin.size();
  const double n = double(pick.size());
  for (size_t p = 0; p < pixels; ++p) {
    double var = 0, mean = 0, sq_bias = 0;
    for (int c = 0; c < 3; ++c) {
      double s = 0, ss = 0;
      for (int i : pick) {
        const double x = m.seeds[size_t(i)].rgb[3 * p + size_t(c)];
        s += x;
        ss += x * x;
      }
      const double mu = s / n;
      var += n > 1 ? std::max(0.0, (ss - n * mu * mu) / (n - 1)) : 0.0;
      mean += mu;
      if (ref) {
        const double d = mu - double(ref->rgb[3 * p + size_t(c)]);
        sq_bias += d * d;
      }
    }
    var /= 3, mean /= 3, sq_bias /= 3;
    for (size_t k = 0; k < binnings.size(); ++k) {
      const int b = binnings[k].bin[p];
      if (b < 0) continue;
      out[k].variance[size_t(b)] += var;
      out[k].mean[size_t(b)] += mean;
      out[k].sq_bias[size_t(b)] += sq_bias;
    }
  }
  return out;
}

// splitmix64: a fixed, portable stream for the bootstrap.
struct SplitMix {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  int below(int n) { return int(next() % std::uint64_t(n)); }
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double at = q * double(v.size() - 1);
  const size_t i = size_t(at);
  return i + 1 < v.size() ? v[i] + (at - double(i)) * (v[i + 1] - v[i]) : v[i];
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

// The image at `path`, which must be width x height unless width is 0
// (the first image read, which sets the size).
ps::Image read_sized(const std::string& path, int* width, int* height) {
  ps::Image im = ps::read_exr(path);
  if (*width == 0) *width = im.width, *height = im.height;
  if (im.width != *width || im.height != *height)
    throw ps::InputError(path + ": " + std::to_string(im.width) + "x" + std::to_string(im.height) + ", not " +
                         std::to_string(*width) + "x" + std::to_string(*height) + " as the first image");
  return im;
}

bool is_option(const std::string& a) { return a.size() > 2 && a[0] == '-' && a[1] == '-'; }

}  // namespace

int main(int argc, char** argv) {
  try {
    int quantile_bins = 10, bootstrap = 1000, width = 0, height = 0;
    std::string ref_path;
    std::vector<Method> methods;
    struct MapArg {
      std::string name, threshold;
      std::vector<std::string> files;
      std::string edges;
    };
    std::vector<MapArg> map_args;
    std::vector<std::string> args(argv + 1, argv + argc);
    auto need = [&](size_t i, size_t k, const std::string& opt) {
      if (i + k >= args.size()) throw ps::InputError(opt + " needs " + std::to_string(k) + " values");
    };
    for (size_t i = 0; i < args.size(); ++i) {
      const std::string& a = args[i];
      if (a == "--bins" || a == "--bootstrap") {
        need(i, 1, a);
        char* end = nullptr;
        const long v = std::strtol(args[++i].c_str(), &end, 10);
        if (*end != '\0' || v < (a == "--bins" ? 1 : 0) || v > 1000000)
          throw ps::InputError(a + " '" + args[i] + "': a whole number" + (a == "--bins" ? " >= 1" : " >= 0"));
        (a == "--bins" ? quantile_bins : bootstrap) = int(v);
      } else if (a == "--reference") {
        need(i, 1, a);
        ref_path = args[++i];
      } else if (a == "--map") {
        need(i, 2, a);
        map_args.push_back({args[i + 1], "", {args[i + 2]}, ""});
        i += 2;
      } else if (a == "--share") {
        need(i, 3, a);
        MapArg m{args[i + 1], args[i + 2], {}, ""};
        for (i += 3; i < args.size() && !is_option(args[i]); ++i) m.files.push_back(args[i]);
        --i;
        map_args.push_back(m);
      } else if (a == "--edges") {
        need(i, 1, a);
        if (map_args.empty()) throw ps::InputError("--edges must follow a --map or --share");
        map_args.back().edges = args[++i];
      } else if (a == "--method") {
        need(i, 2, a);
        Method m{args[++i], {}};
        for (++i; i < args.size() && !is_option(args[i]); ++i) m.seeds.push_back(read_sized(args[i], &width, &height));
        --i;
        if (m.seeds.empty()) throw ps::InputError("--method " + m.name + ": no image given");
        methods.push_back(std::move(m));
      } else {
        throw ps::InputError("unknown argument '" + a + "' (usage in tests/tools/variance_bins.cpp)");
      }
    }
    if (methods.empty()) throw ps::InputError("no --method given (usage in tests/tools/variance_bins.cpp)");
    const size_t pixels = size_t(width) * size_t(height);

    ps::Image ref;
    const bool have_ref = !ref_path.empty();
    if (have_ref) ref = read_sized(ref_path, &width, &height);

    std::vector<Binning> binnings(1);
    binnings[0].name = "image";
    binnings[0].bin.assign(pixels, 0);
    for (const MapArg& a : map_args) {
      Binning b;
      b.name = a.name;
      b.value.assign(pixels, 0.0);
      std::vector<bool> in(pixels);
      double threshold = 0;
      if (!a.threshold.empty()) {
        char* end = nullptr;
        threshold = std::strtod(a.threshold.c_str(), &end);
        if (*end != '\0' || !std::isfinite(threshold)) throw ps::InputError("--share " + a.name + ": threshold '" + a.threshold + "' is not a number");
        if (a.files.empty()) throw ps::InputError("--share " + a.name + ": no map given");
      }
      for (size_t f = 0; f < a.files.size(); ++f) {
        const ps::Image m = read_sized(a.files[f], &width, &height);
        for (size_t p = 0; p < pixels; ++p) {
          const double v = m.rgb[3 * p];
          if (f == 0) in[p] = v > 0;
          if (a.threshold.empty()) b.value[p] = v;
          else b.value[p] += (v > threshold ? 1.0 : 0.0) / double(a.files.size());
        }
      }
      if (!a.edges.empty()) b.edges = parse_edges(a.edges);
      assign_bins(&b, in, quantile_bins);
      binnings.push_back(std::move(b));
    }

    // Point estimates, then the bootstrap.
    std::vector<std::vector<BinSums>> est;
    std::vector<std::vector<int>> all(methods.size());
    for (size_t m = 0; m < methods.size(); ++m) {
      for (int i = 0; i < int(methods[m].seeds.size()); ++i) all[m].push_back(i);
      est.push_back(bin_sums(methods[m], all[m], binnings, have_ref ? &ref : nullptr));
    }
    // boot[m][k][bin]: the resamples' variance and mean sums.
    std::vector<std::vector<std::vector<std::vector<double>>>> boot_var(methods.size()), boot_mean(methods.size()),
        boot_mse(methods.size());
    SplitMix rng{27};
    for (size_t m = 0; m < methods.size(); ++m) {
      boot_var[m].resize(binnings.size());
      boot_mean[m].resize(binnings.size());
      boot_mse[m].resize(binnings.size());
      for (size_t k = 0; k < binnings.size(); ++k) {
        boot_var[m][k].assign(size_t(binnings[k].bins), {});
        boot_mean[m][k].assign(size_t(binnings[k].bins), {});
        boot_mse[m][k].assign(size_t(binnings[k].bins), {});
      }
    }
    for (int r = 0; r < bootstrap; ++r)
      for (size_t m = 0; m < methods.size(); ++m) {
        std::vector<int> pick(all[m].size());
        for (int& i : pick) i = rng.below(int(pick.size()));
        const std::vector<BinSums> s = bin_sums(methods[m], pick, binnings, have_ref ? &ref : nullptr);
        const double n = double(pick.size()), unbias = n > 1 ? n / (n - 1) : 1.0;
        for (size_t k = 0; k < binnings.size(); ++k)
          for (size_t b = 0; b < size_t(binnings[k].bins); ++b) {
            boot_var[m][k][b].push_back(unbias * s[k].variance[b]);
            boot_mean[m][k][b].push_back(s[k].mean[b]);
            // The mean over the drawn seeds of (x - ref)^2: (mean - ref)^2 + variance (n - 1) / n.
            boot_mse[m][k][b].push_back(s[k].sq_bias[b] + s[k].variance[b] * (n > 1 ? (n - 1) / n : 0.0));
          }
      }

    std::printf("map,bin,lo,hi,pixels,method,seeds,mean,variance,variance_lo,variance_hi,ratio,ratio_lo,ratio_hi,"
                "variance_share,ref_mean,bias,bias_lo,bias_hi,bias_sq,ref_noise_sq,mse,mse_lo,mse_hi\n");
    for (size_t k = 0; k < binnings.size(); ++k) {
      const Binning& bn = binnings[k];
      std::vector<double> count(size_t(bn.bins), 0), lo(size_t(bn.bins), 0), hi(size_t(bn.bins), 0), ref_sum(size_t(bn.bins), 0),
          ref_noise(size_t(bn.bins), 0);
      for (size_t p = 0; p < pixels; ++p) {
        const int b = bn.bin[p];
        if (b < 0) continue;
        const double v = bn.value.empty() ? 0.0 : bn.value[p];
        if (count[size_t(b)] == 0 || v < lo[size_t(b)]) lo[size_t(b)] = v;
        if (count[size_t(b)] == 0 || v > hi[size_t(b)]) hi[size_t(b)] = v;
        count[size_t(b)] += 1;
        if (have_ref) {
          ref_sum[size_t(b)] += (double(ref.rgb[3 * p]) + ref.rgb[3 * p + 1] + ref.rgb[3 * p + 2]) / 3;
          if (!ref.sigma.empty())
            for (int c = 0; c < 3; ++c) ref_noise[size_t(b)] += double(ref.sigma[3 * p + size_t(c)]) * ref.sigma[3 * p + size_t(c)] / 3;
        }
      }
      for (size_t b = 0; b < size_t(bn.bins); ++b) {
        if (count[b] == 0) continue;
        const double n = count[b];
        for (size_t m = 0; m < methods.size(); ++m) {
          const double seeds = double(methods[m].seeds.size());
          const double var = est[m][k].variance[b] / n, mean = est[m][k].mean[b] / n;
          const double var_total = est[m][0].variance[0];
          std::string row = bn.name + "," + (k == 0 ? std::string("all") : std::to_string(b)) + "," +
                            (k == 0 ? "-,-" : number(lo[b]) + "," + number(hi[b])) + "," + std::to_string(size_t(n)) + "," +
                            methods[m].name + "," + std::to_string(methods[m].seeds.size()) + "," + number(mean) + "," +
                            number(var);
          const double base = est[0][k].variance[b];
          if (bootstrap > 0) {
            std::vector<double> ratios;
            for (int r = 0; r < bootstrap; ++r)
              ratios.push_back(boot_var[0][k][b][size_t(r)] > 0 ? boot_var[m][k][b][size_t(r)] / boot_var[0][k][b][size_t(r)] : NAN);
            row += "," + number(percentile(boot_var[m][k][b], 0.025) / n) + "," + number(percentile(boot_var[m][k][b], 0.975) / n);
            row += "," + (base > 0 ? number(est[m][k].variance[b] / base) : "-");
            ratios.erase(std::remove_if(ratios.begin(), ratios.end(), [](double x) { return std::isnan(x); }), ratios.end());
            row += ratios.empty() ? ",-,-" : "," + number(percentile(ratios, 0.025)) + "," + number(percentile(ratios, 0.975));
          } else {
            row += ",-,-," + (base > 0 ? number(est[m][k].variance[b] / base) : "-") + ",-,-";
          }
          row += "," + (var_total > 0 ? number(est[m][k].variance[b] / var_total) : "-");
          if (have_ref && ref_sum[b] > 0) {
            const double rm = ref_sum[b] / n;
            row += "," + number(rm) + "," + number(mean / rm - 1);
            if (bootstrap > 0)
              row += "," + number(percentile(boot_mean[m][k][b], 0.025) / n / rm - 1) + "," +
                     number(percentile(boot_mean[m][k][b], 0.975) / n / rm - 1);
            else
              row += ",-,-";
            const double sq_bias = est[m][k].sq_bias[b] / n - var / seeds;
            row += "," + number(sq_bias) + "," + (ref.sigma.empty() ? std::string("-") : number(ref_noise[b] / n)) + "," +
                   number(est[m][k].sq_bias[b] / n + var * (seeds - 1) / seeds);
            row += bootstrap > 0 ? "," + number(percentile(boot_mse[m][k][b], 0.025) / n) + "," +
                                       number(percentile(boot_mse[m][k][b], 0.975) / n)
                                 : ",-,-";
          } else {
            row += have_ref ? "," + number(ref_sum[b] / n) + ",-,-,-,-,-,-,-,-" : ",-,-,-,-,-,-,-,-,-";
          }
          std::printf("%s\n", row.c_str());
        }
      }
    }
  } catch (const ps::InputError& e) {
    std::fprintf(stderr, "variance_bins: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "variance_bins: %s\n", e.what());
    return 1;
  }
  return 0;
}
