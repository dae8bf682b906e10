// The eye pass (SPPM phase 1) against closed forms: emission seen through a
// tinted mirror and through glass is weighted by the eye path's throughput
// T of Eq. (7), and the eye path's Russian roulette divides by its survival
// probability (notes/equations.md, Eq. (7)).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "math/rng.h"
#include "scene/gltf_reader.h"
#include "scene_builders.h"
#include "sppm/eye_pass.h"

namespace ps {
namespace {

using testing::add_quad;
using testing::diffuse;
using testing::look_at;

struct EmissionSamples {
  Rgb sum;          // over every pixel of every iteration
  int64_t lit = 0;  // samples that saw any emission
  int64_t count = 0;
};

// Runs `iterations` eye passes and hands every pixel's emission to `check`.
template <typename Check>
EmissionSamples eye_emission(const Scene& scene, const Camera& camera, int size, int iterations, Check check) {
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, camera, size, size};
  EmissionSamples out;
  for (int i = 1; i <= iterations; ++i) {
    EyePass pass = trace_eye_pass(ctx, 3, i, 16);
    for (const Rgb& e : pass.emission) {
      check(e);
      out.sum += e;
      out.lit += e.is_black() ? 0 : 1;
      ++out.count;
    }
  }
  return out;
}

// The camera looks at a tinted mirror that fills its view; behind the camera
// a lamp, facing the mirror, fills the reflected view. Every pixel sees
// L_e times the mirror's reflectance: T = rho_mirror (Eq. (7), one bounce,
// no roulette), deterministic.
TEST(EyePass, LampSeenInTintedMirrorIsWeightedByReflectance) {
  Scene scene;
  const Rgb reflectance(0.5, 0.25, 0.8), Le(2.0, 3.0, 4.0);
  uint32_t mirror = testing::add_material(scene, testing::mirror(reflectance));
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Le));
  add_quad(scene, Vec3(-5, -5, -1), Vec3(5, -5, -1), Vec3(5, 5, -1), Vec3(-5, 5, -1), mirror);  // faces +z
  add_quad(scene, Vec3(-5, -5, 1), Vec3(-5, 5, 1), Vec3(5, 5, 1), Vec3(5, -5, 1), lamp);        // faces -z
  Camera camera = look_at(Vec3(0, 0, 0), Vec3(0, 0, -1), Vec3(0, 1, 0), 20);
  const Rgb want = Le * reflectance;
  EmissionSamples s = eye_emission(scene, camera, 16, 2, [&](const Rgb& e) {
    EXPECT_NEAR(e.r, want.r, 1e-12);
    EXPECT_NEAR(e.g, want.g, 1e-12);
    EXPECT_NEAR(e.b, want.b, 1e-12);
  });
  EXPECT_EQ(s.lit, s.count);
}

// The lamp sits inside a glass block (n = 1.5), facing the camera, which
// looks at the block's face head-on (a 2 degree view: Fresnel reflectance
// stays at ((n - 1) / (n + 1))^2 = 0.04 to 1e-5). A refracted eye path
// carries T = (1 / n)^2 (radiance is compressed entering the denser side),
// a reflected one leaves the block and sees nothing. So each pixel's
// emission is 0 or exactly L_e / n^2, the latter with probability 1 - F,
// and the mean is (1 - F) L_e / n^2.
TEST(EyePass, LampInsideGlassIsSeenWithEq7Throughput) {
  Scene scene;
  const Real n = Real(1.5);
  const Rgb Le(1.0, 2.0, 0.5);
  uint32_t glass = testing::add_material(scene, testing::glass(n));
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Le));
  testing::add_box(scene, Vec3(-5, -5, -3), Vec3(5, 5, -1), glass);
  add_quad(scene, Vec3(-4, -4, -2), Vec3(4, -4, -2), Vec3(4, 4, -2), Vec3(-4, 4, -2), lamp);  // faces +z
  Camera camera = look_at(Vec3(0, 0, 0), Vec3(0, 0, -1), Vec3(0, 1, 0), 2);
  const double T = 1 / (double(n) * double(n));
  EmissionSamples s = eye_emission(scene, camera, 32, 16, [&](const Rgb& e) {
    if (e.is_black()) return;
    EXPECT_NEAR(e.r, T * Le.r, 1e-6);
    EXPECT_NEAR(e.g, T * Le.g, 1e-6);
    EXPECT_NEAR(e.b, T * Le.b, 1e-6);
  });
  const double F = std::pow((double(n) - 1) / (double(n) + 1), 2);
  const double p = double(s.lit) / double(s.count);
  // Binomial: sd of the refracted share is sqrt(F (1 - F) / count) = 0.0015.
  const double sd = std::sqrt(F * (1 - F) / double(s.count));
  EXPECT_NEAR(p, 1 - F, 5 * sd);
  EXPECT_NEAR(s.sum.g / double(s.count), (1 - F) * T * Le.g, 5 * sd * T * Le.g);
}

// A periscope: two parallel mirrors of reflectance 0.9 (y = 0 facing up,
// y = 1 facing down) and, 60 m away, a lamp between them facing back. The
// camera, halfway up, looks along the gap tilted by atan(0.1): in the
// unfolded picture its rays reach the lamp at height 6.5 +- 0.25, so every
// eye path bounces exactly 6 times. Expected throughput 0.9^6. Roulette
// starts at the third bounce with q = min(0.95, T) = T (all T <= 0.9), so a
// survivor's throughput is exactly 1 after each 1/q: each pixel sees 0 or
// exactly L_e, the latter with probability 0.9^6, and the mean is 0.9^6 L_e.
TEST(EyePass, RouletteSurvivorsCarryOneOverQInAPeriscope) {
  Scene scene;
  const Rgb Le(5.0);
  uint32_t mirror = testing::add_material(scene, testing::mirror(Rgb(0.9)));
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Le));
  add_quad(scene, Vec3(-1, 0, -50), Vec3(-1, 0, 50), Vec3(61, 0, 50), Vec3(61, 0, -50), mirror);
  add_quad(scene, Vec3(-1, 1, -50), Vec3(61, 1, -50), Vec3(61, 1, 50), Vec3(-1, 1, 50), mirror);
  add_quad(scene, Vec3(60, 0, -50), Vec3(60, 0, 50), Vec3(60, 1, 50), Vec3(60, 1, -50), lamp);  // faces -x
  Camera camera = look_at(Vec3(0, 0.5f, 0), Vec3(1, 0.6f, 0), Vec3(0, 1, 0), Real(0.4));
  EmissionSamples s = eye_emission(scene, camera, 32, 8, [&](const Rgb& e) {
    if (e.is_black()) return;
    EXPECT_NEAR(e.r, Le.r, 1e-9);  // T / q = 1 at every roulette
  });
  const double survive = std::pow(0.9, 6);
  const double sd = std::sqrt(survive * (1 - survive) / double(s.count));  // 0.0055
  EXPECT_NEAR(double(s.lit) / double(s.count), survive, 5 * sd);
  EXPECT_NEAR(s.sum.r / double(s.count), survive * Le.r, 5 * sd * Le.r);
}

// The renderer refills one EyePass every iteration: each refill must equal
// a fresh pass of that iteration bit for bit, though the number of hit
// points changes (roulette ends some eye paths before the lamp).
// Two eye passes, entry for entry and bit for bit.
void expect_same_pass(const EyePass& a_pass, const EyePass& b_pass, const std::string& what) {
  EXPECT_EQ(a_pass.rays, b_pass.rays) << what;
  EXPECT_EQ(a_pass.hit_point_of_pixel, b_pass.hit_point_of_pixel) << what;
  ASSERT_EQ(a_pass.emission.size(), b_pass.emission.size()) << what;
  for (size_t p = 0; p < b_pass.emission.size(); ++p)
    ASSERT_TRUE(a_pass.emission[p].r == b_pass.emission[p].r && a_pass.emission[p].g == b_pass.emission[p].g &&
                a_pass.emission[p].b == b_pass.emission[p].b)
        << what << ", pixel " << p;
  ASSERT_EQ(a_pass.hit_points.size(), b_pass.hit_points.size()) << what;
  for (size_t j = 0; j < b_pass.hit_points.size(); ++j) {
    const HitPoint &a = a_pass.hit_points[j], &b = b_pass.hit_points[j];
    ASSERT_TRUE(a.p.x == b.p.x && a.p.y == b.p.y && a.p.z == b.p.z && a.n.x == b.n.x && a.n.y == b.n.y &&
                a.n.z == b.n.z && a.beta.r == b.beta.r && a.beta.g == b.beta.g && a.beta.b == b.beta.b &&
                a.material == b.material && a.pixel == b.pixel)
        << what << ", hit point " << j;
  }
}

TEST(EyePass, RefilledPassEqualsAFreshOne) {
  Scene scene;
  uint32_t mirror = testing::add_material(scene, testing::mirror(Rgb(0.9)));
  uint32_t lamp = testing::add_material(scene, diffuse(0.5, Rgb(5.0)));
  add_quad(scene, Vec3(-1, 0, -50), Vec3(-1, 0, 50), Vec3(61, 0, 50), Vec3(61, 0, -50), mirror);
  add_quad(scene, Vec3(-1, 1, -50), Vec3(61, 1, -50), Vec3(61, 1, 50), Vec3(-1, 1, 50), mirror);
  add_quad(scene, Vec3(60, 0, -50), Vec3(60, 0, 50), Vec3(60, 1, 50), Vec3(60, 1, -50), lamp);
  Camera camera = look_at(Vec3(0, 0.5f, 0), Vec3(1, 0.6f, 0), Vec3(0, 1, 0), Real(0.4));
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, camera, 24, 16};
  EyePass refilled;
  size_t fewest = SIZE_MAX, most = 0;
  for (int i = 1; i <= 6; ++i) {
    trace_eye_pass(ctx, 5, i, 16, &refilled);
    EyePass fresh = trace_eye_pass(ctx, 5, i, 16);
    fewest = std::min(fewest, fresh.hit_points.size());
    most = std::max(most, fresh.hit_points.size());
    expect_same_pass(refilled, fresh, "iteration " + std::to_string(i));
  }
  EXPECT_LT(fewest, most);  // the case the refill must handle: fewer hit points than last time
}

// The plain tier's pass (one pixel at a time, the plain BVH walk) and the
// fast tier's (camera rays made a batch at a time, the 8-wide walk): the
// same hit points, emission and ray count, bit for bit, on the three
// project scenes at widths below, at and above a batch (64 pixels).
TEST(EyePass, PlainAndFastTiersGiveTheSamePass) {
  for (const char* name : {"door", "darkroom", "cornell"}) {
    const Scene scene = read_gltf(std::string(PHOTONSHOOT_SOURCE_DIR) + "/scenes/" + name + ".gltf");
    const EmitterTable emitters = build_emitter_table(scene);
    const Bvh fast_bvh(scene.triangles, scene.degenerate, Tier::fast);
    const Bvh plain_bvh(scene.triangles, scene.degenerate, Tier::plain);
    for (int width : {5, 64, 150}) {
      const RenderContext fast{scene, fast_bvh, emitters, scene.cameras[0], width, 40};
      const RenderContext plain{scene, plain_bvh, emitters, scene.cameras[0], width, 40};
      for (int64_t iteration : {1, 2}) {
        const EyePass a = trace_eye_pass(fast, 9, iteration, 16), b = trace_eye_pass(plain, 9, iteration, 16);
        EXPECT_GT(b.hit_points.size(), size_t(width) * 4) << name;  // a tenth of the pixels at least
        expect_same_pass(a, b, std::string(name) + ", width " + std::to_string(width));
      }
    }
  }
}

// Pixel (x, y)'s camera ray is jittered by the first two numbers of its
// own stream, whatever the image's width (the pass makes its rays in
// batches along a row): on a diffuse wall each hit point is exactly where
// that ray lands, bit for bit, in rows of several batches and a part one.
TEST(EyePass, EachHitPointIsWhereItsPixelsOwnJitteredRayLands) {
  Scene scene;
  uint32_t wall = testing::add_material(scene, diffuse(0.5));
  add_quad(scene, Vec3(-50, -50, -1), Vec3(50, -50, -1), Vec3(50, 50, -1), Vec3(-50, 50, -1), wall);  // faces +z
  Camera camera = look_at(Vec3(0, 0, 0), Vec3(0, 0, -1), Vec3(0, 1, 0), 60);
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  const int width = 150, height = 3;
  RenderContext ctx{scene, bvh, emitters, camera, width, height};
  EyePass pass = trace_eye_pass(ctx, 9, 2, 16);
  ASSERT_EQ(pass.hit_points.size(), size_t(width * height));
  const CameraRaster raster = camera_raster(camera, width, height);
  size_t mismatches = 0;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const uint64_t pixel = pixel_stream(x, y, width);
      Rng rng(mix_seed(9, 2), pixel);
      Real jx = rng.uniform(), jy = rng.uniform();
      Hit hit;
      ASSERT_TRUE(bvh.intersect(camera_ray(raster, Real(x) + jx, Real(y) + jy), &hit));
      const HitPoint& hp = pass.hit_points[size_t(pass.hit_point_of_pixel[pixel])];
      mismatches += !(hp.pixel == int32_t(pixel) && hp.p.x == hit.p.x && hp.p.y == hit.p.y && hp.p.z == hit.p.z);
    }
  EXPECT_EQ(mismatches, 0u);
}

}  // namespace
}  // namespace ps
