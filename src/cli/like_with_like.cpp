#include "cli/like_with_like.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <vector>

#include "image/run_set_test.h"

namespace ps {

namespace {

// The value of a header attribute (photonshoot/<key>), or null.
const std::string* header(const Image& image, const std::string& key) {
  for (const auto& [name, value] : image.metadata)
    if (name == key) return &value;
  return nullptr;
}

std::string text_of(const std::string* value) { return value ? *value : std::string("(none)"); }

bool is_sppm(const std::string* method) { return method && (*method == "ups" || *method == "rapt" || *method == "ours"); }

// The first of `keys` whose header values differ (or one is missing), as
// "key A against B"; empty when all agree.
std::string first_difference(const Image& a, const Image& b, const std::vector<std::string>& keys) {
  for (const std::string& key : keys) {
    const std::string *va = header(a, key), *vb = header(b, key);
    if (!va || !vb || *va != *vb) return key + " " + text_of(va) + " against " + text_of(vb);
  }
  return "";
}

ComparisonPlan no_verdict(const std::string& reason) {
  ComparisonPlan plan;
  plan.noise = "none";
  plan.reason = reason;
  return plan;
}

// What SPPM's expected image depends on, besides the scene (which is what
// the comparison asks about) and the image size (compare_images checks it).
const std::vector<std::string> kSppmSettings = {"iterations_run", "photon_paths", "photons", "alpha",
                                                "radius",         "radius-rule",  "max-depth", "camera"};
const std::vector<std::string> kPathTracerSettings = {"max-depth", "camera"};

// Sets of runs. Header keys that differ from run to run of one procedure:
// its seed, where its files went, its time, what it printed, R_0 drawn
// from the run's own first hit points (--radius 0), and the tier, which
// changes no output (--plain, util/tier.h).
const std::vector<std::string> kPerRunKeys = {"seed",      "out",           "stats",          "dump",
                                              "dump-every", "reference",    "render_seconds", "initial_radius",
                                              "quiet",     "exposure",     "plain"};
// Keys whose difference between the sides is the question asked, not
// another procedure.
const std::vector<std::string> kQuestionKeys = {"scene", "version"};
// What both sides must share, and what SPPM's (the path tracer's) expected
// image depends on besides the scene.
const std::vector<std::string> kSetKeys = {"method", "camera", "iterations_run"};
const std::vector<std::string> kSetSppmSettings = {"photons", "alpha", "radius", "radius-rule", "max-depth"};
const std::vector<std::string> kSetPathTracerSettings = {"max-depth"};

bool listed(const std::vector<std::string>& keys, const std::string& key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// The settings an image records: its header without kPerRunKeys.
std::map<std::string, std::string> settings_of(const Image& image) {
  std::map<std::string, std::string> s;
  for (const auto& [key, value] : image.metadata)
    if (!listed(kPerRunKeys, key)) s[key] = value;
  return s;
}

// The first key (in sorted order, skipping `ignored`) whose value differs
// between two settings, as "key A against B"; empty when all agree.
std::string first_setting_difference(const std::map<std::string, std::string>& a,
                                     const std::map<std::string, std::string>& b,
                                     const std::vector<std::string>& ignored) {
  std::map<std::string, std::string> keys = a;
  keys.insert(b.begin(), b.end());
  for (const auto& [key, unused] : keys) {
    if (listed(ignored, key)) continue;
    auto ia = a.find(key), ib = b.find(key);
    const std::string* va = ia != a.end() ? &ia->second : nullptr;
    const std::string* vb = ib != b.end() ? &ib->second : nullptr;
    if (!va || !vb || *va != *vb) return key + " " + text_of(va) + " against " + text_of(vb);
  }
  return "";
}

std::string fraction(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g", v);
  return text;
}

// Why K runs per side are too few: the smallest p-value they give.
std::string too_few_runs(int k) {
  const int m = kMinimumRunsPerSide;
  return std::to_string(k) + " run" + (k == 1 ? "" : "s") + " on each side: the permutation test needs at least " +
         std::to_string(m) + " (its smallest p-value is 2 / C(2K, K): 2/" + std::to_string(label_splits(m)) + " = " +
         fraction(smallest_p_value(m)) + " at " + std::to_string(m) + ", below 0.01; 2/" +
         std::to_string(label_splits(k)) + " = " + fraction(smallest_p_value(k)) + " at " + std::to_string(k) + ")";
}

}  // namespace

ComparisonPlan plan_comparison(const Image& reference, const std::string& reference_name, const Image& test,
                               const std::string& test_name) {
  const std::string *method_a = header(reference, "method"), *method_b = header(test, "method");
  const std::string *seed_a = header(reference, "seed"), *seed_b = header(test, "seed");
  if (seed_a && seed_b && *seed_a == *seed_b)
    return no_verdict("both runs used seed " + *seed_a +
                      ", so they share their random numbers and are not independent; render one with another --seed");

  if (is_sppm(method_a) || is_sppm(method_b)) {
    if (!is_sppm(method_a) || !is_sppm(method_b)) {
      const std::string& sppm_name = is_sppm(method_a) ? reference_name : test_name;
      const std::string& method = is_sppm(method_a) ? *method_a : *method_b;
      return no_verdict(sppm_name + " is an SPPM image (" + method +
                        "): biased at finite radii and without sigma, so only another run of the same SPPM "
                        "settings with another seed is like it");
    }
    if (*method_a != *method_b)
      return no_verdict("the methods differ (" + *method_a + " against " + *method_b +
                        "): each SPPM method has its own bias at finite radii");
    if (*method_a != "ups")
      return no_verdict(*method_a + ": the Markov chain's state and its image scale (" +
                        (*method_a == "rapt" ? std::string("visible / all uniform paths") : std::string("f of Eq. (11)")) +
                        ") tie every pixel together, so one pair of images backs no verdict");
    const std::string difference = first_difference(reference, test, kSppmSettings);
    if (!difference.empty())
      return no_verdict("the SPPM settings differ (" + difference +
                        "): SPPM is biased at finite radii, and only runs of the same settings share their expected image");
    // The tiles are 8 pixels apart, twice the default R_0 of four pixel
    // footprints (image/tile_sign_test.h); a radius given by hand may span more.
    if (std::strtod(header(reference, "radius")->c_str(), nullptr) != 0)
      return no_verdict("--radius " + *header(reference, "radius") +
                        " was given: the tiles are 8 pixels apart, twice the default R_0 (four pixel footprints), "
                        "and a larger radius would let one photon reach two of them; render both with --radius 0");
    ComparisonPlan plan;
    plan.mode = NoiseMode::pair;
    plan.noise = "pair: like with like, two ups runs of the same settings (";
    for (size_t k = 0; k < kSppmSettings.size(); ++k)
      plan.noise += (k ? ", " : "") + kSppmSettings[k] + " " + *header(reference, kSppmSettings[k]);
    plan.noise += ") and independent seeds " + text_of(seed_a) + " and " + text_of(seed_b) +
                  "; their tiles' differences are the noise estimate";
    return plan;
  }

  if (method_a && method_b && *method_a == "pt" && *method_b == "pt") {
    const std::string difference = first_difference(reference, test, kPathTracerSettings);
    if (!difference.empty())
      return no_verdict("the path tracer's settings differ (" + difference + "): the expected images differ");
  }
  const bool sigma_a = !reference.sigma.empty(), sigma_b = !test.sigma.empty();
  if (!sigma_a && !sigma_b)
    return no_verdict("neither image carries sigma (a path-traced image with 2 or more paths per pixel does)");
  ComparisonPlan plan;
  plan.mode = NoiseMode::sigma;
  plan.reference_sigma = sigma_a;
  plan.test_sigma = sigma_b;
  if (sigma_a && sigma_b) {
    plan.noise = "sigma of both images";
  } else {
    const std::string& with = sigma_a ? reference_name : test_name;
    const std::string& without = sigma_a ? test_name : reference_name;
    plan.noise = "sigma of " + with + " only: " + without +
                 " carries none, so its noise is taken as 0 (right for a much longer reference; otherwise "
                 "a 'no' may be its own noise)";
  }
  return plan;
}

namespace {

// The first reason the seeds give for no verdict: one missing, or one used
// twice in the whole command; empty when every run has its own.
std::string seed_reason(const std::vector<const NamedImage*>& all) {
  std::map<std::string, const NamedImage*> seeds;
  for (const NamedImage* r : all) {
    const std::string* seed = header(*r->image, "seed");
    if (!seed) return r->name + " records no seed: the test needs independent runs, and only their seeds say so";
    auto [it, fresh] = seeds.insert({*seed, r});
    if (!fresh)
      return it->second->name + " and " + r->name + " both used seed " + *seed +
             ", so they share their random numbers and are not independent; render one with another --seed";
  }
  return "";
}

// Why one side's runs are not one procedure (a key missing, or a setting
// that differs from its first run's); empty when they are.
std::string side_reason(const std::vector<NamedImage>& side) {
  const NamedImage& first = side.front();
  for (const std::string& key : kSetKeys)
    if (!header(*first.image, key))
      return first.name + " records no " + key + ": the sides must share method, camera and iterations";
  const auto settings = settings_of(*first.image);
  for (const NamedImage& r : side) {
    const std::string difference = first_setting_difference(settings, settings_of(*r.image), {});
    if (!difference.empty())
      return first.name + " and " + r.name + " differ in " + difference +
             ": the runs of one side must share their settings (as their headers record them)";
  }
  return "";
}

}  // namespace

ComparisonPlan plan_set_comparison(const std::vector<NamedImage>& a, const std::vector<NamedImage>& b) {
  if (a.size() != b.size())
    return no_verdict("A (the images before --) has " + std::to_string(a.size()) + " runs and B " +
                      std::to_string(b.size()) +
                      ": the test splits the run labels into two sides of one size; give both sides the same number");
  if (int(a.size()) < kMinimumRunsPerSide) return no_verdict(too_few_runs(int(a.size())));
  std::vector<const NamedImage*> all;
  for (const auto* side : {&a, &b})
    for (const NamedImage& r : *side) all.push_back(&r);
  for (const std::string& reason : {seed_reason(all), side_reason(a), side_reason(b)})
    if (!reason.empty()) return no_verdict(reason);

  const Image &ia = *a.front().image, &ib = *b.front().image;
  const std::string &method_a = *header(ia, "method"), &method_b = *header(ib, "method");
  for (const std::string* method : {&method_a, &method_b})
    if (*method != "pt" && !is_sppm(method))
      return no_verdict("--method " + *method + " makes the same image whatever the seed: no noise to test against");
  if (is_sppm(&method_a) != is_sppm(&method_b))
    return no_verdict("one side is SPPM (" + (is_sppm(&method_a) ? method_a : method_b) +
                      "), the other the path tracer: SPPM is biased at finite radii, so their expected images differ");
  std::vector<std::string> shared = {"camera", "iterations_run"};
  const std::vector<std::string>& expected_image = is_sppm(&method_a) ? kSetSppmSettings : kSetPathTracerSettings;
  shared.insert(shared.end(), expected_image.begin(), expected_image.end());
  const std::string difference = first_difference(ia, ib, shared);
  if (!difference.empty())
    return no_verdict("the sides differ in " + difference + ": their expected images differ");

  // Two methods differ in the options they read too; the method says it first.
  const std::string procedure = method_a != method_b ? "method " + method_a + " against " + method_b
                                                     : first_setting_difference(settings_of(ia), settings_of(ib), kQuestionKeys);
  if (!procedure.empty() && is_sppm(&method_a) && *header(ia, "radius-rule") != "kz")
    return no_verdict("the sides differ in " + procedure + " and use radius-rule " + *header(ia, "radius-rule") +
                      ": its radii follow each run's photon counts, so only runs of one procedure share their "
                      "expected image (Eq. (13)'s kz rule fixes the radii by the iteration)");

  ComparisonPlan plan;
  plan.mode = NoiseMode::sets;
  plan.exchangeable = procedure.empty();
  const std::string k = std::to_string(a.size());
  plan.noise = "sets: " + k + " runs of " + method_a + " against " + k + " of " + method_b + " (";
  for (size_t i = 0; i < shared.size(); ++i) plan.noise += (i ? ", " : "") + shared[i] + " " + *header(ia, shared[i]);
  plan.noise += ") and " + std::to_string(all.size()) + " distinct seeds; the spread of the runs is the noise estimate";
  if (plan.exchangeable)
    plan.noise += "; one procedure on both sides, so the run labels are exchangeable and the test exact";
  else
    plan.noise += "; the sides are two procedures (" + procedure +
                  "): the test asks whether their runs are draws of one distribution, so a 'no' may be their "
                  "spreads alone; mean_shift says how far apart their expected images are";
  return plan;
}

}  // namespace ps
