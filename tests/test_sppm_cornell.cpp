// SPPM with uniform photon shooting against the path-traced reference on
// the Cornell scene, at a small resolution: the same mean radiance, an
// error that falls as iterations grow, and the glass sphere's caustic in
// both images.
#include <gtest/gtest.h>

#include <cmath>

#include "cornell_fixture.h"
#include "image/metrics.h"
#include "sppm/sppm_renderer.h"

namespace ps {
namespace {

constexpr int kSize = testing::kCornellSize;
using testing::cornell;
const Image& reference() { return testing::cornell_reference(); }

Image ups(int iterations, uint64_t seed) {
  SppmSettings s;
  s.photons_per_pass = 20000;
  s.max_depth = 16;
  s.seed = seed;
  SppmRenderer r(cornell().ctx, s);
  for (int i = 0; i < iterations; ++i) r.run_iteration();
  return r.image();
}

// Image position of a world point seen by the camera (pixels from top-left).
void project(const Camera& cam, const Vec3& p, double* px, double* py) {
  Vec3 d = p - cam.position;
  double z = dot(d, cam.forward);
  double t = std::tan(cam.yfov / 2);
  *px = (dot(d, cam.right) / z / t + 1) / 2 * kSize;
  *py = (1 - dot(d, cam.up) / z / t) / 2 * kSize;
}

// Mean of the 3x3 pixels around the projection of a floor point.
double window_luminance(const Image& im, const Vec3& p) {
  double px, py;
  project(cornell().scene.cameras[0], p, &px, &py);
  int cx = int(px), cy = int(py);
  double sum = 0;
  for (int y = cy - 1; y <= cy + 1; ++y)
    for (int x = cx - 1; x <= cx + 1; ++x) {
      const float* v = im.pixel(x, y);
      sum += Rgb(v[0], v[1], v[2]).luminance();
    }
  return sum / 9;
}

TEST(SppmCornell, MeanRadianceAgreesWithPathTracerWithinTwoPercent) {
  ImageMetrics m = compare_images(reference(), ups(64, 1));
  EXPECT_NEAR(m.mean_r, m.ref_mean_r, 0.02 * m.ref_mean_r);
  EXPECT_NEAR(m.mean_g, m.ref_mean_g, 0.02 * m.ref_mean_g);
  EXPECT_NEAR(m.mean_b, m.ref_mean_b, 0.02 * m.ref_mean_b);
}

TEST(SppmCornell, ErrorFallsAsIterationsGrow) {
  double rmse8 = compare_images(reference(), ups(8, 2)).rmse;
  double rmse32 = compare_images(reference(), ups(32, 2)).rmse;
  EXPECT_LT(rmse32, 0.8 * rmse8) << "rmse at 8 iterations " << rmse8 << ", at 32 " << rmse32;
}

// The glass sphere (centre (0.42, 0.091, 0.11), radius 0.09) focuses the
// lamp's light onto the floor where the line from the lamp's centre
// through the sphere's centre meets it; the floor there is far brighter
// than the directly lit floor between the sphere and the short block.
TEST(SppmCornell, CausticUnderTheGlassSphereAppearsInBoth) {
  const Vec3 lamp(0.278f, 0.5488f, 0.2795f), centre(0.42f, 0.091f, 0.11f);
  Vec3 d = centre - lamp;
  Vec3 caustic = centre + d * (-centre.y / d.y);
  const Vec3 plain_floor(0.278f, 0, 0.05f);
  Image sppm = ups(64, 3);
  double ref_ratio = window_luminance(reference(), caustic) / window_luminance(reference(), plain_floor);
  double ups_ratio = window_luminance(sppm, caustic) / window_luminance(sppm, plain_floor);
  EXPECT_GT(ref_ratio, 2.0);
  EXPECT_GT(ups_ratio, 2.0);
  std::printf("caustic / plain floor: path tracer %.2f, ups %.2f\n", ref_ratio, ups_ratio);
}

}  // namespace
}  // namespace ps
