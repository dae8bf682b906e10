// Photon paths as functions of their uniform vector u (notes/equations.md,
// "Primary sample space"), and the eye pass.
#include <gtest/gtest.h>

#include <cmath>

#include "math/rng.h"
#include "scene_builders.h"
#include "sppm/eye_pass.h"
#include "sppm/photon_path.h"

namespace ps {
namespace {

using testing::add_quad;
using testing::add_room;
using testing::diffuse;
using testing::look_at;

struct World {
  Scene scene;
  Camera camera;
  Bvh* bvh = nullptr;
  EmitterTable emitters;
  ~World() { delete bvh; }
  RenderContext context(int w, int h) const { return RenderContext{scene, *bvh, emitters, camera, w, h}; }
};

// A closed 2 m room (albedo 0.5) with a 0.5 x 0.5 m lamp of radiance 4 under
// its ceiling, facing down.
void make_room(World& w) {
  uint32_t wall = testing::add_material(w.scene, diffuse(0.5));
  uint32_t lamp = testing::add_material(w.scene, diffuse(0.0, Rgb(4.0, 2.0, 1.0)));
  add_room(w.scene, Vec3(-1, 0, -1), Vec3(1, 2, 1), wall);
  add_quad(w.scene, Vec3(-0.25f, 1.99f, -0.25f), Vec3(0.25f, 1.99f, -0.25f), Vec3(0.25f, 1.99f, 0.25f),
           Vec3(-0.25f, 1.99f, 0.25f), lamp);
  w.camera = look_at(Vec3(0, 1, -0.9f), Vec3(0, 1, 1), Vec3(0, 1, 0), 60);
  w.bvh = new Bvh(w.scene.triangles, w.scene.degenerate);
  w.emitters = build_emitter_table(w.scene);
}

TEST(PhotonPath, DimensionFollowsTheLayout) {
  EXPECT_EQ(photon_path_dimension(1), 9);
  EXPECT_EQ(photon_path_dimension(16), 69);
}

TEST(PhotonPath, FirstDepositCarriesEmittedFluxAndLandsBelowTheLamp) {
  World w;
  make_room(w);
  RenderContext ctx = w.context(8, 8);
  std::vector<Real> u(size_t(photon_path_dimension(4)), Real(0.5));
  u[3] = Real(0.01);  // nearly straight down
  PhotonPath path;
  trace_photon_path(ctx, u.data(), 4, &path);
  ASSERT_GE(path.deposits.size(), 1u);
  // One emitter quad = two triangles of area 0.125 each, each chosen with
  // probability 1/2: flux = L_e * pi * A / p_l = L_e * pi * 0.25.
  const PhotonDeposit& d = path.deposits[0];
  EXPECT_NEAR(d.flux.r, 4.0 * kPiD * 0.25, 1e-9);
  EXPECT_NEAR(d.flux.g, 2.0 * kPiD * 0.25, 1e-9);
  EXPECT_NEAR(d.p.y, 0.0, 1e-5);            // on the floor
  EXPECT_LT(std::abs(d.p.x), 0.5);
  EXPECT_GT(d.wi.y, 0.9);                    // arrived from above
}

TEST(PhotonPath, SameVectorSamePathAndUnusedSlotsChangeNothing) {
  World w;
  make_room(w);
  RenderContext ctx = w.context(8, 8);
  Rng rng(3);
  const int depth = 6;
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<Real> u(size_t(photon_path_dimension(depth)));
    for (Real& v : u) v = rng.uniform();
    PhotonPath a, b;
    trace_photon_path(ctx, u.data(), depth, &a);
    trace_photon_path(ctx, u.data(), depth, &b);
    ASSERT_EQ(a.deposits.size(), b.deposits.size());
    for (size_t k = 0; k < a.deposits.size(); ++k) EXPECT_EQ(a.deposits[k].p, b.deposits[k].p);
    // The slots of bounces the path never reached drive nothing.
    size_t used = size_t(5 + 4 * a.segments);
    for (size_t k = used; k < u.size(); ++k) u[k] = rng.uniform();
    PhotonPath c;
    trace_photon_path(ctx, u.data(), depth, &c);
    ASSERT_EQ(a.deposits.size(), c.deposits.size());
    for (size_t k = 0; k < a.deposits.size(); ++k) EXPECT_EQ(a.deposits[k].p, c.deposits[k].p);
  }
}

// Russian roulette keeps the expected flux: over many paths, the mean
// number of deposits times flux per bounce matches the geometric series of
// the albedo. Here: mean flux deposited at bounce k = Phi * rho^k.
TEST(PhotonPath, RouletteKeepsExpectedFluxPerBounce) {
  World w;
  make_room(w);
  RenderContext ctx = w.context(8, 8);
  Rng rng(9);
  const int depth = 4, n = 40000;
  std::vector<double> sum(depth, 0.0);
  std::vector<Real> u(size_t(photon_path_dimension(depth)));
  PhotonPath path;
  for (int i = 0; i < n; ++i) {
    for (Real& v : u) v = rng.uniform();
    trace_photon_path(ctx, u.data(), depth, &path);
    for (size_t k = 0; k < path.deposits.size(); ++k) sum[k] += path.deposits[k].flux.r;
  }
  const double phi = 4.0 * kPiD * 0.25;
  // The lamp's back faces the ceiling 1 cm away and is black: each bounce
  // off the walls keeps rho = 0.5 of the flux, except what hits the lamp.
  EXPECT_NEAR(sum[0] / n, phi, 1e-9 * phi);
  for (int k = 1; k < depth; ++k) {
    double ratio = sum[size_t(k)] / sum[size_t(k - 1)];
    EXPECT_NEAR(ratio, 0.5, 0.03) << "bounce " << k;
  }
}

// A double-sided emitter radiates from both faces: u[3] picks the side
// (half the paths each way) and the flux carries both sides' power,
// L_e * pi * A * 2 / p_l.
TEST(PhotonPath, DoubleSidedEmitterSendsHalfThePathsEachWayWithBothSidesFlux) {
  World w;
  uint32_t wall = testing::add_material(w.scene, diffuse(0.5));
  Material lamp = diffuse(0.0, Rgb(2.0));
  lamp.double_sided = true;
  uint32_t l = testing::add_material(w.scene, lamp);
  add_room(w.scene, Vec3(-1, 0, -1), Vec3(1, 2, 1), wall);
  add_quad(w.scene, Vec3(-0.25f, 1, -0.25f), Vec3(0.25f, 1, -0.25f), Vec3(0.25f, 1, 0.25f), Vec3(-0.25f, 1, 0.25f), l);
  w.bvh = new Bvh(w.scene.triangles, w.scene.degenerate);
  w.emitters = build_emitter_table(w.scene);
  RenderContext ctx = w.context(4, 4);
  Rng rng(21);
  int up = 0, n = 4000;
  std::vector<Real> u(size_t(photon_path_dimension(2)));
  PhotonPath path;
  for (int i = 0; i < n; ++i) {
    for (Real& v : u) v = rng.uniform();
    trace_photon_path(ctx, u.data(), 2, &path);
    ASSERT_FALSE(path.deposits.empty());
    up += path.deposits[0].p.y > 1;
    EXPECT_NEAR(path.deposits[0].flux.r, 2.0 * kPiD * 0.25 * 2, 1e-9);
  }
  EXPECT_NEAR(double(up) / n, 0.5, 0.03);
}

TEST(EyePass, HitPointsSitOnDiffuseSurfacesAndMirrorWeighsThem) {
  Scene scene;
  uint32_t m = testing::add_material(scene, testing::mirror(Rgb(0.8, 0.6, 0.4)));
  uint32_t wall = testing::add_material(scene, diffuse(0.5, Rgb(0.0)));
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(3.0)));
  add_quad(scene, Vec3(-1, -1, -1), Vec3(1, -1, -1), Vec3(1, 1, 1), Vec3(-1, 1, 1), m);  // plane y = z
  add_quad(scene, Vec3(-10, 3, -10), Vec3(10, 3, -10), Vec3(10, 3, 10), Vec3(-10, 3, 10), wall);  // ceiling, faces down
  add_quad(scene, Vec3(-10, -3, -10), Vec3(-10, -3, 10), Vec3(10, -3, 10), Vec3(10, -3, -10), lamp);  // floor lamp, faces up
  Camera cam = look_at(Vec3(0, 0, -3), Vec3(0, 0, 0), Vec3(0, 1, 0), 10);
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, cam, 6, 6};
  EyePass pass = trace_eye_pass(ctx, 1, 1, 8);
  ASSERT_EQ(pass.hit_points.size(), 36u);
  for (const HitPoint& hp : pass.hit_points) {
    EXPECT_NEAR(hp.p.y, 3.0, 1e-4);             // reflected up onto the ceiling
    EXPECT_DOUBLE_EQ(hp.beta.r, 0.8);           // eye throughput = mirror reflectance
    EXPECT_DOUBLE_EQ(hp.beta.b, 0.4);
    EXPECT_LT(hp.n.y, 0);                        // turned to the eye's side (down)
    EXPECT_EQ(pass.hit_point_of_pixel[size_t(hp.pixel)], &hp - pass.hit_points.data());
  }
  // Looking the other way, the camera sees the lamp: emission, no hit point needed
  // for it to show (it is diffuse, so it also becomes a hit point).
  Camera down = look_at(Vec3(0, 0, -3), Vec3(0, -3, -3), Vec3(0, 0, 1), 10);
  RenderContext ctx2{scene, bvh, emitters, down, 4, 4};
  EyePass pass2 = trace_eye_pass(ctx2, 1, 1, 8);
  for (const Rgb& e : pass2.emission) EXPECT_DOUBLE_EQ(e.r, 3.0);
}

}  // namespace
}  // namespace ps
