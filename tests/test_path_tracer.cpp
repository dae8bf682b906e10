// The path tracer against closed-form answers: it is the reference every
// photon-mapping test compares with, so it is checked on its own here.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/triangle_sampling.h"
#include "render/pt/path_tracer.h"
#include "scene_builders.h"
#include "view_factor.h"

namespace ps {
namespace {

using testing::add_quad;
using testing::add_room;
using testing::diffuse;
using testing::corner_view_factor;
using testing::look_at;

struct Rendered {
  Image image;
  Rgb mean;
};

Rendered render(const Scene& scene, const Camera& cam, int size, int spp, uint64_t seed = 7, int max_depth = 64) {
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, cam, size, size};
  PathTracerSettings s;
  s.spp = spp;
  s.seed = seed;
  s.max_depth = max_depth;
  s.quiet = true;
  PathTracerStats stats;
  Rendered r{render_path_traced(ctx, s, &stats), Rgb()};
  for (size_t i = 0; i < r.image.rgb.size(); i += 3)
    r.mean += Rgb(r.image.rgb[i], r.image.rgb[i + 1], r.image.rgb[i + 2]);
  r.mean = r.mean / double(size * size);
  return r;
}

// A closed diffuse room whose every wall emits L_e and reflects rho:
// L = L_e (1 + rho + rho^2 + ...) = L_e / (1 - rho) everywhere (furnace).
TEST(PathTracer, ClosedFurnaceGivesEmissionOverOneMinusAlbedo) {
  for (double rho : {0.3, 0.6}) {
    Scene scene;
    uint32_t wall = testing::add_material(scene, diffuse(rho, Rgb(1.0, 0.5, 2.0)));
    add_room(scene, Vec3(-1, -1, -1), Vec3(1, 1.5, 2), wall);
    Camera cam = look_at(Vec3(0.1f, 0.2f, 0.3f), Vec3(0.7f, -0.4f, 1.5f), Vec3(0, 1, 0), 70);
    Rendered r = render(scene, cam, 16, 64);
    double k = 1 / (1 - rho);
    EXPECT_NEAR(r.mean.r, 1.0 * k, 0.01 * k) << "rho " << rho;
    EXPECT_NEAR(r.mean.g, 0.5 * k, 0.005 * k) << "rho " << rho;
    EXPECT_NEAR(r.mean.b, 2.0 * k, 0.02 * k) << "rho " << rho;
  }
}

// A diffuse floor under a square emitter facing down: the floor's radiance
// at the point below the centre is rho * L_e * F, F the view factor
// (irradiance pi L_e F, times rho / pi). Catches a wrong pi or a double cosine.
TEST(PathTracer, DiffusePlaneUnderSquareEmitterMatchesItsIrradiance) {
  const double rho = 0.5, Le = 3.0, side = 2.0, h = 1.0;
  Scene scene;
  uint32_t floor = testing::add_material(scene, diffuse(rho));
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(Le)));
  add_quad(scene, Vec3(-20, 0, -20), Vec3(-20, 0, 20), Vec3(20, 0, 20), Vec3(20, 0, -20), floor);  // faces +y
  Real s = Real(side / 2);
  add_quad(scene, Vec3(-s, Real(h), -s), Vec3(s, Real(h), -s), Vec3(s, Real(h), s), Vec3(-s, Real(h), s), lamp);  // faces -y
  // A narrow camera between floor and lamp sees only the floor's centre.
  Camera cam = look_at(Vec3(0, 0.5f, 0), Vec3(0, 0, 0), Vec3(0, 0, 1), 0.5f);
  Rendered r = render(scene, cam, 8, 256);
  double expected = rho * Le * 4 * corner_view_factor(side / 2, side / 2, h);
  EXPECT_NEAR(r.mean.r, expected, 0.01 * expected);
  EXPECT_NEAR(r.mean.g, expected, 0.01 * expected);
}

// A mirror of reflectance R tilted 45 degrees in front of a large emitter:
// every pixel shows exactly R * L_e (no randomness reaches the result).
TEST(PathTracer, MirrorShowsEmitterTimesReflectance) {
  Scene scene;
  uint32_t m = testing::add_material(scene, testing::mirror(Rgb(0.8, 0.6, 0.4)));
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(5.0)));
  // Mirror: the plane y = z through the origin, normal (0, 1, -1)/sqrt2 towards the camera at -z.
  add_quad(scene, Vec3(-1, -1, -1), Vec3(1, -1, -1), Vec3(1, 1, 1), Vec3(-1, 1, 1), m);
  // Emitter above, facing down, large enough to fill every reflected ray.
  add_quad(scene, Vec3(-10, 3, -10), Vec3(10, 3, -10), Vec3(10, 3, 10), Vec3(-10, 3, 10), lamp);
  Camera cam = look_at(Vec3(0, 0, -3), Vec3(0, 0, 0), Vec3(0, 1, 0), 10);
  Rendered r = render(scene, cam, 8, 4);
  for (size_t i = 0; i < r.image.rgb.size(); i += 3) {
    EXPECT_FLOAT_EQ(r.image.rgb[i], 4.0f);
    EXPECT_FLOAT_EQ(r.image.rgb[i + 1], 3.0f);
    EXPECT_FLOAT_EQ(r.image.rgb[i + 2], 2.0f);
  }
}

// An emitter seen through a glass slab at near-normal incidence: with
// Fresnel reflectance F = ((n-1)/(n+1))^2 at each face and every internal
// reflection summed, the slab transmits (1 - F) / (1 + F) of the radiance;
// the (eta)^2 radiance factors of entering and leaving cancel.
TEST(PathTracer, GlassSlabTransmitsFresnelShare) {
  const double n = 1.5, Le = 2.0;
  Scene scene;
  Material glass;
  glass.kind = MaterialKind::Glass;
  glass.ior = Real(n);
  uint32_t g = testing::add_material(scene, glass);
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(Le)));
  // A closed slab 0 <= z <= 0.2 with outward faces (a room reversed).
  Scene inward;
  add_room(inward, Vec3(-5, -5, 0), Vec3(5, 5, 0.2f), 0);
  for (const Triangle& t : inward.triangles) testing::add_triangle(scene, t.p[0], t.p[2], t.p[1], g);
  add_quad(scene, Vec3(-50, -50, 3), Vec3(-50, 50, 3), Vec3(50, 50, 3), Vec3(50, -50, 3), lamp);  // faces -z
  Camera cam = look_at(Vec3(0, 0, -2), Vec3(0, 0, 1), Vec3(0, 1, 0), 1);
  Rendered r = render(scene, cam, 8, 512, 3, 256);
  double F = std::pow((n - 1) / (n + 1), 2);
  double expected = Le * (1 - F) / (1 + F);
  EXPECT_NEAR(r.mean.r, expected, 0.01 * expected);
}

TEST(PathTracer, SameSeedGivesBitIdenticalImage) {
  Scene scene;
  uint32_t wall = testing::add_material(scene, diffuse(0.5));
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(4.0)));
  add_room(scene, Vec3(-1, -1, -1), Vec3(1, 1, 1), wall);
  add_quad(scene, Vec3(-0.3f, 0.99f, -0.3f), Vec3(0.3f, 0.99f, -0.3f), Vec3(0.3f, 0.99f, 0.3f), Vec3(-0.3f, 0.99f, 0.3f), lamp);
  Camera cam = look_at(Vec3(0, 0, -0.9f), Vec3(0, 0, 1), Vec3(0, 1, 0), 60);
  Rendered a = render(scene, cam, 12, 4, 11), b = render(scene, cam, 12, 4, 11), c = render(scene, cam, 12, 4, 12);
  EXPECT_EQ(a.image.rgb, b.image.rgb);
  EXPECT_NE(a.image.rgb, c.image.rgb);
}

// The emitter table keeps each emitter's unit normal and p_l / A, computed
// once (issue 13, part 4): a light sample must be the very bits of sampling
// its triangle afresh, as before, so no path-traced or photon pixel moves.
TEST(PathTracer, LightSamplesAreTheBitsOfSamplingTheTriangleAfresh) {
  Scene scene;
  uint32_t wall = testing::add_material(scene, diffuse(0.5));
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(4.0, 2.0, 1.0)));
  uint32_t dim = testing::add_material(scene, diffuse(0.0, Rgb(0.5)));
  add_room(scene, Vec3(-1, -1, -1), Vec3(1, 1, 1), wall);
  add_quad(scene, Vec3(-0.3f, 0.99f, -0.3f), Vec3(0.3f, 0.97f, -0.3f), Vec3(0.31f, 0.9f, 0.3f),
           Vec3(-0.3f, 0.99f, 0.3f), lamp);
  add_quad(scene, Vec3(0.9f, -0.5f, 0.1f), Vec3(0.9f, -0.5f, 0.1003f), Vec3(0.9001f, -0.4997f, 0.1003f),
           Vec3(0.9f, -0.4997f, 0.1f), dim);
  EmitterTable table = build_emitter_table(scene);
  ASSERT_EQ(table.triangle.size(), 4u);
  Rng rng(3, 0);
  for (int i = 0; i < 2000; ++i) {
    double u_pick = rng.uniform_double();
    Real u1 = rng.uniform(), u2 = rng.uniform();
    EmitterPoint e = sample_emitter_point(scene, table, u_pick, u1, u2);
    int32_t t = table.triangle[e.entry];
    Hit fresh = sample_point_on_triangle(scene.triangles[size_t(t)], t, u1, u2);
    ASSERT_EQ(e.hit.triangle, t);
    ASSERT_TRUE(e.hit.p == fresh.p && e.hit.p_error == fresh.p_error && e.hit.ng == fresh.ng) << "sample " << i;
    ASSERT_TRUE(e.hit.b0 == fresh.b0 && e.hit.b1 == fresh.b1 && e.hit.b2 == fresh.b2) << "sample " << i;
    ASSERT_EQ(e.pdf_area, table.pdf[e.entry] / table.area[e.entry]);
    ASSERT_EQ(emitter_pdf_area(table, t), table.pdf[e.entry] / table.area[e.entry]);
  }
  EXPECT_EQ(emitter_pdf_area(table, 0), 0.0);  // a wall
}

}  // namespace
}  // namespace ps
