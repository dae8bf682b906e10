// The path tracer at a time budget (render/pt/path_tracing_rounds.h): the
// rounds' mean and standard error on values whose answer is known, and a
// run without a budget being the one-round render bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <vector>

#include "render/pt/path_tracing_rounds.h"
#include "cli_runner.h"
#include "scene_builders.h"

namespace ps {
namespace {

using testing::CliResult;
using testing::read_file_bytes;
using testing::run_cli;
using testing::scratch_dir;
using testing::source_path;

Image constant_image(int w, int h, float v) {
  Image image(w, h);
  for (float& x : image.rgb) x = v;
  return image;
}

// Rounds 1, 2, 6 in every value: mean 3, squared deviations 4 + 1 + 9 = 14,
// sigma^2 = 14 / ((3 - 1) 3) = 7 / 3; three batches.
TEST(PathTracingRounds, MeanAndStandardErrorOfTheRoundsAreTheBatchFormula) {
  RoundMean sum;
  for (float v : {1.0f, 2.0f, 6.0f}) add_round(sum, constant_image(2, 1, v));
  Image image = round_mean_image(sum, 2, 1);
  ASSERT_EQ(image.sigma.size(), image.rgb.size());
  for (size_t i = 0; i < image.rgb.size(); ++i) {
    EXPECT_FLOAT_EQ(image.rgb[i], 3.0f);
    EXPECT_FLOAT_EQ(image.sigma[i], float(std::sqrt(7.0 / 3.0)));
  }
  bool batches = false;
  for (const auto& [k, v] : image.metadata) batches |= (k == "sigma_batches" && v == "3");
  EXPECT_TRUE(batches);
}

TEST(PathTracingRounds, OneRoundHasNoMeanImageAndSizesMustAgree) {
  RoundMean sum;
  add_round(sum, constant_image(2, 2, 1.0f));
  EXPECT_THROW(round_mean_image(sum, 2, 2), std::invalid_argument);
  EXPECT_THROW(add_round(sum, constant_image(3, 2, 1.0f)), std::invalid_argument);
}

TEST(PathTracingRounds, RoundZeroKeepsTheSeedAndLaterRoundsDiffer) {
  EXPECT_EQ(round_seed(42, 0), 42u);
  EXPECT_NE(round_seed(42, 1), 42u);
  EXPECT_NE(round_seed(42, 1), round_seed(42, 2));
}

// No budget: one round, the plain render bit for bit (values and sigma).
TEST(PathTracingRounds, WithoutABudgetTheImageIsThePlainRender) {
  Scene scene;
  uint32_t wall = testing::add_material(scene, testing::diffuse(0.5, Rgb(1.0, 1.0, 1.0)));
  testing::add_room(scene, Vec3(-1, -1, -1), Vec3(1, 1.5, 2), wall);
  Camera cam = testing::look_at(Vec3(0.1f, 0.2f, 0.3f), Vec3(0.7f, -0.4f, 1.5f), Vec3(0, 1, 0), 70);
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, cam, 6, 5};
  PathTracerSettings s;
  s.spp = 4;
  s.seed = 9;
  s.quiet = true;
  PathTracerStats a, b;
  Image plain = render_path_traced(ctx, s, &a);
  int64_t rounds = 0;
  double seconds = 0;
  Image timed = render_path_traced_rounds(ctx, s, PathTracingRounds{}, &b, &rounds, &seconds);
  EXPECT_EQ(rounds, 1);
  EXPECT_EQ(plain.rgb, timed.rgb);
  EXPECT_EQ(plain.sigma, timed.sigma);
  EXPECT_EQ(a.camera_rays, b.camera_rays);
}

// The command line at a budget: rounds until it is spent, the CSV's rows at
// rounds 1, 2, 4, ... and its last row at the run's round count, which the
// stats and the header give too (render_seconds >= the budget).
TEST(PathTracingRounds, RenderAtATimeBudgetRecordsItsRounds) {
  const std::string dir = scratch_dir("pt-rounds");
  const std::string base = "render " + source_path("scenes/cornell.gltf") + " --method pt --width 8 --height 8 --quiet";
  ASSERT_EQ(run_cli(base + " --spp 64 --seed 5 --out " + dir + "/ref.exr").status, 0);
  CliResult r = run_cli(base + " --spp 1 --seconds 0.2 --reference " + dir + "/ref.exr --stats " + dir +
                        "/t.json --out " + dir + "/t.exr");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream csv(dir + "/t.convergence.csv");
  std::string line, last;
  std::getline(csv, line);
  EXPECT_EQ(line, "iteration,photon_paths,render_seconds,rmse,relmse");
  std::vector<int64_t> its;
  while (std::getline(csv, line)) {
    its.push_back(std::stoll(line));
    last = line;
  }
  ASSERT_GT(its.size(), 0u);
  const size_t n = its.size();
  for (size_t i = 0; i + 1 < n; ++i) EXPECT_EQ(its[i], int64_t(1) << i) << "row " << i;
  const int64_t rounds = its.back(), power = int64_t(1) << (n - 1);
  // the last row: the next checkpoint, or a round count between the last two
  EXPECT_TRUE(rounds == power || (n >= 2 && rounds > power / 2 && rounds < power)) << rounds;
  EXPECT_GE(std::stod(last.substr(last.find(',', last.find(',') + 1) + 1)), 0.2);
  const std::string stats = read_file_bytes(dir + "/t.json");
  EXPECT_NE(stats.find("\"iterations\": " + std::to_string(rounds) + ","), std::string::npos) << stats;
  EXPECT_NE(stats.find("\"paths_per_pixel\": " + std::to_string(rounds) + ","), std::string::npos) << stats;
}

}  // namespace
}  // namespace ps
