#include "cli/like_with_like.h"

#include <cstdlib>
#include <vector>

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

}  // namespace ps
