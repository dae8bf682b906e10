// Which verdict compare allows from the headers (cli/like_with_like.h): the
// same seed, an SPPM image against anything but a run of the same SPPM
// settings, the chain methods, and path tracers cut at other depths get no
// verdict, each with its reason; otherwise the sigma of whichever image has one.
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

}  // namespace
}  // namespace ps
