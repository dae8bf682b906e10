// photonshoot compare A.exr B.exr: B's error against A as the reference,
// one "name: value" line per metric, then the noise-aware verdict: is B the
// same image as A up to noise? (notes/formats.md, "Noise-aware comparison").
#include <cstdio>
#include <string>

#include "cli/commands.h"
#include "cli/output_paths.h"
#include "cli/like_with_like.h"
#include "image/exr_io.h"
#include "image/metrics.h"
#include "image/noise_test.h"
#include "image/png_preview.h"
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

}  // namespace

int run_compare(const Args& args) {
  if (args.has(option::diff))
    check_outputs({{"the reference", args.positional[0]}, {"the test image", args.positional[1]}},
                  {{"--diff", args.text(option::diff)}, {"the PNG preview of --diff", preview_path_for(args.text(option::diff))}});
  const std::string& reference_name = args.positional[0];
  const std::string& test_name = args.positional[1];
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

  if (args.has(option::diff)) {
    Image diff = difference_image(reference, test, names);
    write_exr(args.text(option::diff), diff);
    write_png_preview(preview_path_for(args.text(option::diff)), diff, 0.0);
  }
  return 0;
}

}  // namespace ps
