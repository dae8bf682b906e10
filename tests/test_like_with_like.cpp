// Which verdict compare allows from the headers (cli/like_with_like.h): the
// same seed, an SPPM image against anything but a run of the same SPPM
// settings, the chain methods, and path tracers cut at other depths get no
// verdict, each with its reason; otherwise the sigma of whichever image has one.
// Sets of runs: too few or unequal sides, a seed used twice, a side of
// mixed settings, sides of other iterations or expected-image settings get
// none; sides of other methods a verdict that says they are two procedures.
#include <string>

#include <gtest/gtest.h>

#include "cli/like_with_like.h"

namespace ps {
namespace {

Image with_headers(std::vector<std::pair<std::string, std::string>> metadata, bool sigma) {
  Image image(2, 2);
  if (sigma) image.sigma.assign(image.rgb.size(), 0.1f);
  image.metadata = std::move(metadata);
  return image;
}

Image pt(const std::string& seed, bool sigma = true, const std::string& depth = "16") {
  return with_headers({{"method", "pt"}, {"seed", seed}, {"max-depth", depth}, {"camera", "0"}}, sigma);
}

Image ups(const std::string& seed, const std::string& photons = "50000", const std::string& method = "ups") {
  return with_headers({{"method", method}, {"seed", seed}, {"iterations_run", "16"}, {"photon_paths", "800000"},
                       {"photons", photons}, {"alpha", "0.7"}, {"radius", "0"}, {"radius-rule", "kz"},
                       {"max-depth", "16"}, {"camera", "0"}},
                      false);
}

bool says(const ComparisonPlan& plan, const std::string& words) {
  return plan.reason.find(words) != std::string::npos || plan.noise.find(words) != std::string::npos;
}

TEST(LikeWithLike, PathTracedImagesUseTheirSigma) {
  ComparisonPlan plan = plan_comparison(pt("1"), "a.exr", pt("2"), "b.exr");
  EXPECT_EQ(plan.mode, NoiseMode::sigma);
  EXPECT_TRUE(plan.reference_sigma && plan.test_sigma);
  plan = plan_comparison(pt("1"), "a.exr", with_headers({}, false), "theirs.exr");
  EXPECT_EQ(plan.mode, NoiseMode::sigma);
  EXPECT_TRUE(plan.reference_sigma);
  EXPECT_FALSE(plan.test_sigma);
  EXPECT_TRUE(says(plan, "sigma of a.exr only: theirs.exr carries none")) << plan.noise;
  plan = plan_comparison(with_headers({}, false), "theirs.exr", pt("1"), "b.exr");
  EXPECT_TRUE(!plan.reference_sigma && plan.test_sigma);
}

TEST(LikeWithLike, TheSameSeedIsNotIndependent) {
  const ComparisonPlan plan = plan_comparison(pt("7"), "a.exr", pt("7"), "b.exr");
  EXPECT_EQ(plan.mode, NoiseMode::none);
  EXPECT_TRUE(says(plan, "both runs used seed 7")) << plan.reason;
  EXPECT_EQ(plan_comparison(ups("7"), "a.exr", ups("7"), "b.exr").mode, NoiseMode::none);
}

TEST(LikeWithLike, PathTracersCutAtOtherDepthsDiffer) {
  const ComparisonPlan plan = plan_comparison(pt("1", true, "16"), "a.exr", pt("2", true, "32"), "b.exr");
  EXPECT_EQ(plan.mode, NoiseMode::none);
  EXPECT_TRUE(says(plan, "max-depth 16 against 32")) << plan.reason;
}

TEST(LikeWithLike, NeitherSigmaGivesNoVerdict) {
  const ComparisonPlan plan = plan_comparison(with_headers({}, false), "a.exr", with_headers({}, false), "b.exr");
  EXPECT_EQ(plan.mode, NoiseMode::none);
  EXPECT_TRUE(says(plan, "neither image carries sigma")) << plan.reason;
}

TEST(LikeWithLike, SppmOnlyAgainstTheSameSettingsAndAnotherSeed) {
  ComparisonPlan plan = plan_comparison(ups("1"), "a.exr", ups("2"), "b.exr");
  EXPECT_EQ(plan.mode, NoiseMode::pair);
  EXPECT_TRUE(says(plan, "like with like")) << plan.noise;
  EXPECT_TRUE(says(plan, "seeds 1 and 2")) << plan.noise;

  plan = plan_comparison(ups("1"), "a.exr", ups("2", "20000"), "b.exr");
  EXPECT_EQ(plan.mode, NoiseMode::none);
  EXPECT_TRUE(says(plan, "photons 50000 against 20000")) << plan.reason;

  Image no_iterations = ups("2");
  no_iterations.metadata.erase(no_iterations.metadata.begin() + 2);
  plan = plan_comparison(ups("1"), "a.exr", no_iterations, "b.exr");
  EXPECT_EQ(plan.mode, NoiseMode::none);
  EXPECT_TRUE(says(plan, "iterations_run 16 against (none)")) << plan.reason;

  Image radius_a = ups("1"), radius_b = ups("2");
  radius_a.metadata[6].second = radius_b.metadata[6].second = "0.02";
  plan = plan_comparison(radius_a, "a.exr", radius_b, "b.exr");
  EXPECT_EQ(plan.mode, NoiseMode::none);
  EXPECT_TRUE(says(plan, "--radius 0.02 was given")) << plan.reason;

  plan = plan_comparison(pt("1"), "ref.exr", ups("2"), "ups.exr");
  EXPECT_EQ(plan.mode, NoiseMode::none);
  EXPECT_TRUE(says(plan, "ups.exr is an SPPM image")) << plan.reason;

  plan = plan_comparison(ups("1"), "a.exr", ups("2", "50000", "rapt"), "b.exr");
  EXPECT_EQ(plan.mode, NoiseMode::none);
  EXPECT_TRUE(says(plan, "methods differ (ups against rapt)")) << plan.reason;

  for (const char* chain : {"rapt", "ours"}) {
    plan = plan_comparison(ups("1", "50000", chain), "a.exr", ups("2", "50000", chain), "b.exr");
    EXPECT_EQ(plan.mode, NoiseMode::none) << chain;
    EXPECT_TRUE(says(plan, "tie every pixel together")) << plan.reason;
  }
}

// K runs of one procedure, seeds from `first_seed`, files "<prefix>1.exr"...
struct RunSet {
  std::vector<Image> images;
  std::vector<std::string> names;
  std::vector<NamedImage> named() const {
    std::vector<NamedImage> n;
    for (size_t i = 0; i < images.size(); ++i) n.push_back({&images[i], names[i]});
    return n;
  }
};

RunSet run_set(const std::string& prefix, int first_seed, int k, const std::string& method = "ours") {
  RunSet set;
  for (int i = 0; i < k; ++i) {
    set.images.push_back(ups(std::to_string(first_seed + i), "50000", method));
    set.images.back().metadata.push_back({"out", prefix + std::to_string(i + 1) + ".exr"});
    set.images.back().metadata.push_back({"render_seconds", std::to_string(1.5 + i)});
    set.images.back().metadata.push_back({"initial_radius", std::to_string(0.069 + 0.001 * i)});
    set.names.push_back(prefix + std::to_string(i + 1) + ".exr");
  }
  return set;
}

void set_header(Image& image, const std::string& key, const std::string& value) {
  for (auto& [name, v] : image.metadata)
    if (name == key) v = value;
}

TEST(LikeWithLike, SetsOfOneProcedureAreExchangeable) {
  const RunSet a = run_set("a", 1, 8), b = run_set("b", 9, 8);
  const ComparisonPlan plan = plan_set_comparison(a.named(), b.named());
  EXPECT_EQ(plan.mode, NoiseMode::sets);
  EXPECT_TRUE(plan.exchangeable);
  EXPECT_TRUE(says(plan, "sets: 8 runs of ours against 8 of ours")) << plan.noise;
  EXPECT_TRUE(says(plan, "16 distinct seeds")) << plan.noise;
  EXPECT_TRUE(says(plan, "one procedure on both sides")) << plan.noise;
  // The scene is what is asked about: sides of two scenes are still one procedure.
  RunSet brighter = run_set("b", 9, 8);
  for (Image& im : brighter.images) im.metadata.push_back({"scene", "lamp102.gltf"});
  RunSet plain = run_set("a", 1, 8);
  for (Image& im : plain.images) im.metadata.push_back({"scene", "cornell.gltf"});
  EXPECT_TRUE(plan_set_comparison(plain.named(), brighter.named()).exchangeable);
}

// The tier (--plain) changes no output, so runs of both tiers are one
// procedure, within a side and between the sides.
TEST(LikeWithLike, SetsMayMixThePlainAndTheFastTier) {
  RunSet a = run_set("a", 1, 6), b = run_set("b", 7, 6);
  for (size_t i = 0; i < a.images.size(); ++i) a.images[i].metadata.push_back({"plain", i % 2 ? "1" : ""});
  for (Image& im : b.images) im.metadata.push_back({"plain", "1"});
  const ComparisonPlan plan = plan_set_comparison(a.named(), b.named());
  EXPECT_EQ(plan.mode, NoiseMode::sets) << plan.reason;
  EXPECT_TRUE(plan.exchangeable) << plan.noise;
}

// No verdict for sets a and b, for a reason that holds `words`.
::testing::AssertionResult refused_with(const RunSet& a, const RunSet& b, const std::string& words) {
  const ComparisonPlan plan = plan_set_comparison(a.named(), b.named());
  if (plan.mode == NoiseMode::none && plan.reason.find(words) != std::string::npos)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << (plan.mode == NoiseMode::none ? "reason: " + plan.reason
                                                                          : "a verdict: " + plan.noise);
}

TEST(LikeWithLike, SetsNeedFiveRunsOnEachSideAndTheSameNumber) {
  const RunSet four_a = run_set("a", 1, 4), four_b = run_set("b", 9, 4);
  EXPECT_TRUE(refused_with(four_a, four_b, "4 runs on each side: the permutation test needs at least 5"));
  EXPECT_TRUE(refused_with(four_a, four_b, "2/252 = 0.0079 at 5"));
  EXPECT_TRUE(refused_with(four_a, four_b, "2/70 = 0.029 at 4"));
  EXPECT_TRUE(refused_with(run_set("a", 1, 8), run_set("b", 9, 6), "has 8 runs and B 6"));
}

TEST(LikeWithLike, SetsRefuseASeedUsedTwiceNamingBothFiles) {
  RunSet a = run_set("a", 1, 5), b = run_set("b", 6, 5);
  set_header(b.images[2], "seed", "4");
  EXPECT_TRUE(refused_with(a, b, "a4.exr and b3.exr both used seed 4"));
  // Within a side too.
  set_header(b.images[2], "seed", "7");
  EXPECT_TRUE(refused_with(a, b, "b2.exr and b3.exr both used seed 7"));
  b.images[4].metadata.erase(b.images[4].metadata.begin() + 1);  // "seed"
  set_header(b.images[2], "seed", "8");
  EXPECT_TRUE(refused_with(a, b, "b5.exr records no seed"));
}

TEST(LikeWithLike, SetsRefuseASideOfMixedSettingsNamingTheFiles) {
  RunSet a = run_set("a", 1, 5), b = run_set("b", 6, 5);
  set_header(a.images[3], "photons", "20000");
  EXPECT_TRUE(refused_with(a, b, "a1.exr and a4.exr differ in photons 50000 against 20000"));
  // A key one run has and another has not.
  a = run_set("a", 1, 5);
  b.images[1].metadata.push_back({"interrupted", "SIGINT"});
  EXPECT_TRUE(refused_with(a, b, "b1.exr and b2.exr differ in interrupted (none) against SIGINT"));
}

TEST(LikeWithLike, SetsMustShareIterationsCameraAndTheExpectedImage) {
  const RunSet a = run_set("a", 1, 5);
  RunSet b = run_set("b", 6, 5);
  for (Image& im : b.images) set_header(im, "iterations_run", "32");
  EXPECT_TRUE(refused_with(a, b, "the sides differ in iterations_run 16 against 32"));
  b = run_set("b", 6, 5);
  for (Image& im : b.images) set_header(im, "alpha", "0.5");
  EXPECT_TRUE(refused_with(a, b, "alpha 0.7 against 0.5"));
  b = run_set("b", 6, 5);
  for (Image& im : b.images) im.metadata.erase(im.metadata.begin() + 9);  // "camera"
  EXPECT_TRUE(refused_with(a, b, "b1.exr records no camera"));
  // The path tracer is unbiased, SPPM is not.
  RunSet pts;
  for (int i = 0; i < 5; ++i) {
    pts.images.push_back(pt(std::to_string(20 + i)));
    pts.images.back().metadata.push_back({"iterations_run", "16"});
    pts.names.push_back("pt.exr");
  }
  EXPECT_TRUE(refused_with(a, pts, "one side is SPPM (ours), the other the path tracer"));
  // A deterministic method has no noise.
  EXPECT_TRUE(refused_with(a, run_set("e", 40, 5, "eyelight"), "--method eyelight makes the same image"));
}

TEST(LikeWithLike, SetsOfTwoMethodsAreTwoProcedures) {
  const RunSet ours = run_set("o", 1, 8), ups_set = run_set("u", 9, 8, "ups");
  const ComparisonPlan plan = plan_set_comparison(ups_set.named(), ours.named());
  EXPECT_EQ(plan.mode, NoiseMode::sets);
  EXPECT_FALSE(plan.exchangeable);
  EXPECT_TRUE(says(plan, "two procedures (method ups against ours)")) << plan.noise;
  EXPECT_TRUE(says(plan, "a 'no' may be their spreads alone")) << plan.noise;
  // Under the PPM radius rule the radii follow each run's photon counts.
  RunSet ppm_ours = run_set("o", 1, 8), ppm_ups = run_set("u", 9, 8, "ups");
  for (auto* side : {&ppm_ours, &ppm_ups})
    for (Image& im : side->images) set_header(im, "radius-rule", "ppm");
  EXPECT_TRUE(refused_with(ppm_ups, ppm_ours, "use radius-rule ppm"));
  // One procedure under the PPM rule is fine.
  RunSet more_ppm_ours = run_set("p", 30, 8);
  for (Image& im : more_ppm_ours.images) set_header(im, "radius-rule", "ppm");
  EXPECT_EQ(plan_set_comparison(ppm_ours.named(), more_ppm_ours.named()).mode, NoiseMode::sets);
}

}  // namespace
}  // namespace ps
