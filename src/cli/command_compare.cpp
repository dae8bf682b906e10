// photonshoot compare A.exr B.exr: B's error against A as the reference,
// one "name: value" line per metric, then the noise-aware verdict: is B the
// same image as A up to noise? (notes/formats.md, "Noise-aware comparison").
// compare A1.exr ... -- B1.exr ...: the same for two sets of independent
// runs, the metrics of B's mean image against A's, the verdict from the
// runs' spread (image/run_set_test.h); one image a side is the pair form.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "cli/output_paths.h"
#include "cli/like_with_like.h"
#include "image/exr_io.h"
#include "image/metrics.h"
#include "image/noise_test.h"
#include "image/png_preview.h"
#include "image/run_set_test.h"
#include "image/tile_sign_test.h"

namespace ps {

namespace {

void line(const char* name, const std::string& value) { std::printf("%s: %s\n", name, value.c_str()); }

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

void print_verdict(bool consistent) {
  line("false_alarm_rate", number(kFalseAlarmRate));
  line("consistent", consistent ? "yes" : "no");
}

void print_no_verdict(const std::string& reason) {
  line("consistent", "none");
  line("reason", reason);
}

void print_sigma_test(const NoiseTest& t) {
  line("values", std::to_string(t.values));
  line("zero_variance_values", std::to_string(t.zero_variance));
  line("z_rms", number(t.z_rms));
  line("z_max", number(t.z_max));
  line("frac_z_gt_3", number(t.frac_z_gt_3));
  line("variance_ratio", number(t.variance_ratio));
  line("z_excess", number(t.z_excess));
  line("p_value", number(t.p_value));
  line("z_shift", number(t.z_shift));
  line("p_value_shift", number(t.p_value_shift));
  line("max_test_values", std::to_string(t.max_test_values));
  line("p_value_max", number(t.p_value_max));
  line("test", "p_value: excess of sum d^2 over sum sigma^2 over the pixels (the chi-square, pooled), at " +
                   number(kExcessLevel) + "; p_value_shift: mean shift, at " + number(kShiftLevel) +
                   "; p_value_max: largest |z|, at " + number(kMaxLevel));
  print_verdict(t.consistent);
}

void print_pair_test(const Image& a, const Image& b) {
  const TileSignTest t = tile_sign_test(a, b);
  line("tiles", std::to_string(t.tiles) + " (" + std::to_string(kTileSize) + "x" + std::to_string(kTileSize) +
                    " pixels, " + std::to_string(kTileGap) + " apart)");
  if (t.tiles < kMinimumTiles) {
    print_no_verdict("only " + std::to_string(t.tiles) + " tiles with light, " + std::to_string(kMinimumTiles) +
                     " needed for a verdict at " + number(kFalseAlarmRate) + "; render at least " +
                     std::to_string(kTileCell * 4) + "x" + std::to_string(kTileCell * 3) + " pixels");
    return;
  }
  line("z_shift", number(t.z_shift));
  line("p_value", number(t.p_value));
  line("test", "sign-flip randomization of the tiles' relative differences, " + std::to_string(kSignFlipDraws) +
                   " draws");
  print_verdict(t.p_value >= kFalseAlarmRate);
}

const char* const kChannelNames[3] = {"r", "g", "b"};

std::string region_text(const ImageRegion& r, int width, int height, int channel) {
  const std::string where = r.x0 == 0 && r.y0 == 0 && r.x1 == width && r.y1 == height
                                ? std::string("the whole image")
                                : "x " + std::to_string(r.x0) + "-" + std::to_string(r.x1 - 1) + ", y " +
                                      std::to_string(r.y0) + "-" + std::to_string(r.y1 - 1);
  return where + ", channel " + kChannelNames[channel];
}

void print_set_test(const RunSetTest& t, int width, int height, bool exchangeable) {
  const int k = t.runs_per_side;
  line("runs", std::to_string(k) + " against " + std::to_string(k));
  line("entries", std::to_string(t.entries) + " (the whole image and " + std::to_string(kRegionGrid) + "x" +
                      std::to_string(kRegionGrid) + " regions, each channel; " + std::to_string(t.constant_entries) +
                      " equal in every run left out)");
  line("mean_a", number(t.mean_a) + " +- " + number(t.mean_a_se));
  line("mean_b", number(t.mean_b) + " +- " + number(t.mean_b_se));
  // (B - A) / A of the whole image's mean, the effect's size; A = 0 has none.
  if (t.mean_a != 0) {
    const double se = std::sqrt(t.mean_a_se * t.mean_a_se + t.mean_b_se * t.mean_b_se) / std::abs(t.mean_a);
    line("mean_shift", number((t.mean_b - t.mean_a) / t.mean_a) + " +- " + number(se));
  } else {
    line("mean_shift", "none (the mean of A is 0)");
  }
  line("z_max", number(t.z_max));
  if (t.entries > 0) line("z_max_at", region_text(t.z_max_region, width, height, t.z_max_channel));
  line("label_splits", std::to_string(t.splits) + (t.enumerated ? " (all)" : " (drawn at random)"));
  line("p_value", number(t.p_value));
  line("test", std::string("largest |z| over the entries, z = the difference of the side means in units of its "
                               "spread over all runs; p_value: the share of the splits of the ") +
                   std::to_string(2 * k) + " run labels into two sides with a z_max as large (" +
                   (exchangeable ? "exact" : "exact for one distribution; two procedures may differ in spread alone") + ")");
  print_verdict(t.p_value >= kFalseAlarmRate);
}

// --diff and its preview, checked against the inputs before any work.
void check_diff_output(const Args& args, const std::vector<NamedPath>& inputs) {
  if (args.has(option::diff))
    check_outputs(inputs, {{"--diff", args.text(option::diff)},
                           {"the PNG preview of --diff", preview_path_for(args.text(option::diff))}});
}

// |test - reference| into --diff, when it is given.
void write_diff(const Args& args, const Image& reference, const Image& test, const ImageNames& names) {
  if (!args.has(option::diff)) return;
  Image diff = difference_image(reference, test, names);
  write_exr(args.text(option::diff), diff);
  write_png_preview(preview_path_for(args.text(option::diff)), diff, 0.0);
}

int compare_pair(const Args& args, const std::string& reference_name, const std::string& test_name) {
  check_diff_output(args, {{"the reference", reference_name}, {"the test image", test_name}});
  Image reference = read_exr(reference_name);
  Image test = read_exr(test_name);
  const ImageNames names{reference_name, test_name};
  ImageMetrics m = compare_images(reference, test, kRelMseEpsilon, names);
  const ComparisonPlan plan = plan_comparison(reference, reference_name, test, test_name);
  // Every input error (a bad sigma) is found before the first line is printed.
  NoiseTest sigma_test;
  if (plan.mode == NoiseMode::sigma) {
    const NoiseInput a{&reference, reference_name, plan.reference_sigma,
                       plan.reference_sigma ? sigma_degrees_of_freedom(reference, reference_name) : 0.0};
    const NoiseInput b{&test, test_name, plan.test_sigma,
                       plan.test_sigma ? sigma_degrees_of_freedom(test, test_name) : 0.0};
    sigma_test = noise_test(a, b);
  }

  std::fputs(format_metrics(m).c_str(), stdout);
  line("noise", plan.noise);
  if (plan.mode == NoiseMode::sigma) print_sigma_test(sigma_test);
  else if (plan.mode == NoiseMode::pair) print_pair_test(reference, test);
  else print_no_verdict(plan.reason);
  write_diff(args, reference, test, names);
  return 0;
}

int compare_sets(const Args& args, const std::vector<std::string>& a_names, const std::vector<std::string>& b_names) {
  std::vector<std::string> names = a_names;
  names.insert(names.end(), b_names.begin(), b_names.end());
  std::vector<NamedPath> inputs;
  for (const std::string& n : names) inputs.push_back({"an input image", n});
  check_diff_output(args, inputs);
  std::vector<Image> images;
  for (const std::string& n : names) images.push_back(read_exr(n));
  // Sizes and finite values, each image named (against the first).
  for (size_t i = 1; i < images.size(); ++i) compare_images(images[0], images[i], kRelMseEpsilon, {names[0], names[i]});
  std::vector<NamedImage> a, b;
  std::vector<const Image*> runs_a, runs_b;
  for (size_t i = 0; i < images.size(); ++i) {
    const bool in_a = i < a_names.size();
    (in_a ? a : b).push_back({&images[i], names[i]});
    (in_a ? runs_a : runs_b).push_back(&images[i]);
  }
  const Image mean_a = mean_of_runs(runs_a), mean_b = mean_of_runs(runs_b);
  const ImageNames mean_names{"the mean of A's runs", "the mean of B's runs"};
  const ImageMetrics m = compare_images(mean_a, mean_b, kRelMseEpsilon, mean_names);
  const ComparisonPlan plan = plan_set_comparison(a, b);
  RunSetTest set_test;
  if (plan.mode == NoiseMode::sets) set_test = run_set_test(runs_a, runs_b);

  std::fputs(format_metrics(m).c_str(), stdout);
  line("noise", plan.noise);
  if (plan.mode == NoiseMode::sets) print_set_test(set_test, mean_a.width, mean_a.height, plan.exchangeable);
  else print_no_verdict(plan.reason);
  write_diff(args, mean_a, mean_b, mean_names);
  return 0;
}

}  // namespace

int run_compare(const Args& args) {
  const auto& words = args.positional;
  const auto separator = std::find(words.begin(), words.end(), kSetSeparator);
  if (separator == words.end()) return compare_pair(args, words[0], words[1]);
  const std::vector<std::string> a(words.begin(), separator), b(separator + 1, words.end());
  if (a.size() == 1 && b.size() == 1) return compare_pair(args, a[0], b[0]);
  return compare_sets(args, a, b);
}

}  // namespace ps
