// Shading normals (glTF NORMAL): the adjoint correction by hand, the
// BSDF's traps (directions between the two hemispheres, refraction about
// a shading normal that would cross the wrong way), the gather's normals,
// the reader, and whole renders: a flat mesh with NORMAL is bit-identical
// to one without, a smooth diffuse sphere renders alike by pt and SPPM
// (and unlike without the correction), a smooth mirror sphere reflects an
// emitter where optics puts it, and a glass sphere's caustic carries the
// same power in both.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "gltf_text.h"
#include "smooth_scenes.h"
#include "render/bsdf.h"
#include "render/pt/path_tracer.h"
#include "render/shading_correction.h"
#include "scene/gltf_reader.h"
#include "scene/scene_summary.h"
#include "sppm/photon_gather.h"
#include "sppm/photon_path.h"
#include "sppm/sppm_renderer.h"
#include "util/error.h"

namespace ps {
namespace {

using testing::add_quad;
using testing::diffuse;
using testing::look_at;

const Vec3 kNg(0, 0, 1);
const Vec3 kNs(0.6f, 0, 0.8f);  // 36.87 degrees off ng

// Worked by hand: wo = ng: |wo.ns| = 0.8, |wo.ng| = 1; wi = (0.8, 0, 0.6):
// |wi.ng| = 0.6, |wi.ns| = 0.48 + 0.48 = 0.96. 0.8 * 0.6 / (1 * 0.96) = 0.5;
// with wo and wi swapped 0.96 * 1 / (0.6 * 0.8) = 2: not symmetric.
TEST(AdjointCorrection, MatchesTheFormulaByHandAndIsNotSymmetric) {
  const Vec3 wo(0, 0, 1), wi(0.8f, 0, 0.6f);
  EXPECT_NEAR(adjoint_shading_correction(wo, wi, kNs, kNg), 0.5, 1e-6);
  EXPECT_NEAR(adjoint_shading_correction(wi, wo, kNs, kNg), 2.0, 1e-6);
  // Signs do not matter (absolute values): the normals turned either way.
  EXPECT_NEAR(adjoint_shading_correction(wo, wi, -kNs, kNg), 0.5, 1e-6);
}

TEST(AdjointCorrection, ExactlyOneWhenTheNormalsCoincide) {
  Rng rng(3, 0);
  for (int i = 0; i < 1000; ++i) {
    Vec3 wo = normalize(Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform()));
    Vec3 wi = normalize(Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, rng.uniform()));
    Vec3 n = normalize(Vec3(rng.uniform() - 0.5f, rng.uniform() - 0.5f, 1));
    ASSERT_EQ(adjoint_shading_correction(wo, wi, n, n), 1.0);
    ASSERT_EQ(shading_cosine_ratio(wo, n, face_forward(n, wo)), dot(wo, n) > 0 ? 1.0 : 0.0);
  }
}

// |w_o . n_g| = 0 (the photon arrives in the geometric plane) and
// |w_i . n_s| = 0 give 0, never an infinity or a NaN.
TEST(AdjointCorrection, ZeroDenominatorGivesZero) {
  const Vec3 in_plane(1, 0, 0);
  EXPECT_EQ(adjoint_shading_correction(in_plane, Vec3(0, 0, 1), kNs, kNg), 0.0);
  const Vec3 on_shading_horizon(0.8f, 0, -0.6f);
  EXPECT_EQ(adjoint_shading_correction(Vec3(0, 0, 1), on_shading_horizon, kNs, kNg), 0.0);
  EXPECT_EQ(shading_cosine_ratio(in_plane, kNs, kNg), 0.0);
}

// max(0, w.ns) / |w.ng|: 0.8 straight above; 0 for a direction above ng but
// below the shading horizon (w = (-0.8, 0, 0.6): w.ns = -0.48 + 0.48 = 0, and
// a little further down it is negative).
TEST(AdjointCorrection, ShadingCosineRatioByHand) {
  EXPECT_NEAR(shading_cosine_ratio(Vec3(0, 0, 1), kNs, kNg), 0.8, 1e-6);
  EXPECT_EQ(shading_cosine_ratio(normalize(Vec3(-0.9f, 0, 0.5f)), kNs, kNg), 0.0);
}

// A diffuse direction drawn about ns that would pass below ng is refused
// (f = 0): no light through the surface, in either transport mode.
TEST(ShadingBsdf, DiffuseNeverLeavesThroughTheSurface) {
  Material m = diffuse(0.8);
  const Vec3 wo = normalize(Vec3(0.3f, 0.2f, 1));
  for (TransportMode mode : {TransportMode::Radiance, TransportMode::Importance}) {
    int refused = 0, taken = 0;
    Rng rng(5, 1);
    for (int i = 0; i < 4000; ++i) {
      BsdfSample bs;
      if (!sample_bsdf(m, kNg, kNs, wo, rng.uniform(), rng.uniform(), rng.uniform(), mode, &bs)) {
        ++refused;
        continue;
      }
      ++taken;
      ASSERT_GT(dot(bs.wi, kNg), 0) << "a diffuse direction below the surface";
      ASSERT_TRUE(bs.weight.max() > 0 && std::isfinite(bs.weight.max()));
    }
    EXPECT_GT(taken, 3000);
    // About ns (Radiance) part of the lobe lies below ng: those are refused.
    if (mode == TransportMode::Radiance) {
      EXPECT_GT(refused, 100);
    }
  }
  // Next-event estimation: light below ng is not seen, though above ns;
  // light above ng but below ns gets the shading cosine 0.
  EXPECT_EQ(diffuse_cosine(kNg, kNs, wo, normalize(Vec3(0.9f, 0, -0.1f))), 0.0);
  EXPECT_EQ(diffuse_cosine(kNg, kNs, wo, normalize(Vec3(-0.9f, 0, 0.3f))), 0.0);
  EXPECT_NEAR(diffuse_cosine(kNg, kNs, wo, Vec3(0, 0, 1)), 0.8, 1e-6);
}

// Seen from a direction above ng but below the shading horizon, a surface
// is not black: a diffuse eye path scatters with its full albedo; a mirror
// and glass reflect about ng instead of into the surface.
TEST(ShadingBsdf, ViewBelowTheShadingHorizonIsNotBlack) {
  const Vec3 wo = normalize(Vec3(-0.9f, 0, 0.3f));  // wo.ng > 0, wo.ns < 0
  ASSERT_GT(dot(wo, kNg), 0);
  ASSERT_LT(dot(wo, kNs), 0);
  Material d = diffuse(0.8);
  double sum = 0;
  Rng rng(6, 0);
  for (int i = 0; i < 2000; ++i) {
    BsdfSample bs;
    if (sample_bsdf(d, kNg, kNs, wo, 0, rng.uniform(), rng.uniform(), TransportMode::Radiance, &bs)) sum += bs.weight.r;
  }
  EXPECT_GT(sum / 2000, 0.6);  // 0.8 times the share of the lobe above ng
  Material mirror = testing::mirror(Rgb(0.9));
  BsdfSample bs;
  ASSERT_TRUE(sample_bsdf(mirror, kNg, kNs, wo, 0, 0, 0, TransportMode::Radiance, &bs));
  EXPECT_GT(dot(bs.wi, kNg), 0);
  EXPECT_NEAR(bs.wi.x, -wo.x, 1e-6);  // about ng
  EXPECT_NEAR(bs.wi.z, wo.z, 1e-6);
  Material glass;
  glass.kind = MaterialKind::Glass;
  ASSERT_TRUE(sample_bsdf(glass, kNg, kNs, wo, Real(0.999), 0, 0, TransportMode::Radiance, &bs));
  EXPECT_LT(dot(bs.wi, kNg), 0);  // refracted into the glass
}

// A photon arriving above ng but below ns meets the kernel's zero (an eye
// path weighs light from there by max(0, wi.ns) = 0): it is absorbed.
TEST(ShadingBsdf, PhotonFromBelowTheShadingHorizonIsAbsorbed) {
  Material d = diffuse(0.8);
  BsdfSample bs;
  EXPECT_FALSE(sample_bsdf(d, kNg, kNs, normalize(Vec3(-0.9f, 0, 0.3f)), 0, Real(0.3), Real(0.3),
                           TransportMode::Importance, &bs));
  EXPECT_TRUE(sample_bsdf(d, kNg, kNs, Vec3(0, 0, 1), 0, Real(0.3), Real(0.3), TransportMode::Importance, &bs));
}

// Refraction about a strongly tilted ns can leave on wo's side of ng (and
// reflection can enter it); such an event is redone about ng, so that
// every reflected direction stays outside and every refracted one crosses.
TEST(ShadingBsdf, SpecularDirectionsAlwaysKeepTheirSideOfNg) {
  Material glass;
  glass.kind = MaterialKind::Glass;
  const Vec3 ns = normalize(Vec3(0.9f, 0, 0.45f));
  int redone = 0;
  for (int i = 0; i <= 200; ++i) {
    double phi = kPiD * i / 200;
    for (double elevation : {0.05, 0.3, 0.8, 1.4}) {
      Vec3 wo(Real(std::cos(phi) * std::cos(elevation)), Real(std::sin(phi) * std::cos(elevation)),
              Real(std::sin(elevation)));
      for (Vec3 n_g : {kNg, -kNg}) {
        Vec3 w = dot(wo, n_g) > 0 ? wo : -wo;  // from the front and from inside
        for (Real u_lobe : {Real(0.001), Real(0.999)}) {
          BsdfSample bs;
          ASSERT_TRUE(sample_bsdf(glass, n_g, ns, w, u_lobe, 0, 0, TransportMode::Radiance, &bs));
          // The lobe by its weight: 1 for reflection, (eta_o / eta_t)^2 != 1 for refraction.
          bool refraction = bs.weight.r != 1.0;
          double side = double(dot(bs.wi, n_g)) * double(dot(w, n_g));
          if (refraction) {
            EXPECT_LT(side, 0) << "refracted without crossing the surface";
          } else {
            EXPECT_GT(side, 0) << "reflected into the surface";
          }
          redone += (bs.ns == face_forward(n_g, w)) ? 1 : 0;
        }
      }
    }
  }
  EXPECT_GT(redone, 0) << "the test should reach the fallback about ng";
  Material mirror = testing::mirror(Rgb(1.0));
  for (int i = 1; i < 100; ++i) {
    Vec3 wo = normalize(Vec3(Real(std::cos(kPiD * i / 100)), 0, Real(0.2)));
    BsdfSample bs;
    ASSERT_TRUE(sample_bsdf(mirror, kNg, ns, wo, 0, 0, 0, TransportMode::Radiance, &bs));
    EXPECT_GT(dot(bs.wi, kNg), 0);
  }
}

// The gather: a hit point's geometric normal n decides which photons face
// it (counted in M); the photon's own shading factor, from where it
// landed, weighs it. Eq. (8) reads positions only (no normal).
TEST(ShadingGather, FacingByTheHitPointsNgWeightByThePhotonsShading) {
  Scene scene;
  testing::add_material(scene, diffuse(0.5));
  std::vector<HitPoint> hps = {HitPoint{Vec3(0, 0, 0), kNg, Rgb(1.0), 0, 0}};
  HitPointKdTree tree({hps[0].p}, {Real(0.1)});
  PhotonSums sums;
  sums.reset(1);
  PhotonPath path;
  path.deposits = {PhotonDeposit{Vec3(0, 0, 0), normalize(Vec3(0.9f, 0, -0.1f)), Rgb(10.0), 1.0},  // below ng
                   PhotonDeposit{Vec3(0, 0, 0), normalize(Vec3(-0.9f, 0, 0.3f)), Rgb(10.0), 0.0},
                   PhotonDeposit{Vec3(0, 0, 0), Vec3(0, 0, 1), Rgb(10.0), 0.8}};
  size_t counted = record_photon_path(path, 1.0, hps, tree, scene, &sums);
  EXPECT_EQ(counted, 2u);
  EXPECT_DOUBLE_EQ(sums.M[0], 2.0);
  // (0.5 / pi) * 10 * 0.8 from the third; the second counts and adds 0.
  EXPECT_NEAR(sums.phi[0].r, 0.5 / kPiD * 10.0 * 0.8, 1e-9);
}

// A photon landing on a smooth triangle keeps max(0, w.ns) / (w.ng) of its
// landing point: a floor triangle whose corner normals all lean by
// (0.6, 0, 0.8) about +y... here all corners carry ns = (0.6, 0.8, 0), so
// the interpolated normal is that everywhere; a lamp straight above sends
// photons with w = (0, 1, 0) up to a cosine-weighted spread.
TEST(ShadingGather, PhotonCarriesTheShadingFactorOfItsLandingPoint) {
  Scene scene;
  uint32_t floor = testing::add_material(scene, diffuse(0.5));
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(1.0)));
  testing::add_triangle(scene, Vec3(-5, 0, -5), Vec3(-5, 0, 5), Vec3(5, 0, 0), floor);
  scene.vertex_normals.push_back(VertexNormals{{Vec3(0.6f, 0.8f, 0), Vec3(0.6f, 0.8f, 0), Vec3(0.6f, 0.8f, 0)}});
  add_quad(scene, Vec3(-0.1f, 1, -0.1f), Vec3(0.1f, 1, -0.1f), Vec3(0.1f, 1, 0.1f), Vec3(-0.1f, 1, 0.1f), lamp);
  testing::pad_normals(scene);
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  Camera camera = look_at(Vec3(0, 2, -2), Vec3(0, 0, 0), Vec3(0, 1, 0), 40);
  RenderContext ctx{scene, bvh, emitters, camera, 4, 4};
  std::vector<Real> u(size_t(photon_path_dimension(1)), Real(0.3));
  PhotonPath path;
  trace_photon_path(ctx, u.data(), 1, &path);
  ASSERT_EQ(path.deposits.size(), 1u);
  const PhotonDeposit& d = path.deposits[0];
  double want = std::max(0.0, 0.6 * d.wi.x + 0.8 * d.wi.y) / d.wi.y;
  EXPECT_NEAR(d.shading, want, 1e-6);
  EXPECT_GT(std::abs(d.shading - 1.0), 0.01);
}

// Reader ---------------------------------------------------------------------

// A triangle in the z = 0 plane (face normal +z) with corner normals
// (1, 1, 0) (not unit: normalized on reading), under a node that scales x by 2:
// normals map by the inverse transpose diag(1/2, 1, 1): (0.5, 1, 0) / |.| =
// (1, 2, 0) / sqrt(5).
TEST(ShadingNormalsReader, WorldSpaceByInverseTransposeAndNormalized) {
  std::string dir = testing::scratch_dir("normals-reader");
  testing::GltfText g;
  g.primitives.push_back({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)},
                          {Vec3(1, 1, 0), Vec3(1, 1, 0), Vec3(1, 1, 0)}, 0});
  g.primitives.push_back({{Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(0, 1, 1)}, {}, 0});
  g.node_extra = "\"scale\":[2,1,1],";
  g.write(dir + "/n.gltf");
  Scene s = read_gltf(dir + "/n.gltf");
  ASSERT_EQ(s.vertex_normals.size(), 2u);
  for (const Vec3& n : s.vertex_normals[0].n) {
    EXPECT_NEAR(n.x, 1 / std::sqrt(5.0), 1e-6);
    EXPECT_NEAR(n.y, 2 / std::sqrt(5.0), 1e-6);
    EXPECT_NEAR(n.z, 0, 1e-6);
  }
  EXPECT_TRUE(s.vertex_normals[1].flat());
  ASSERT_EQ(s.meshes_with_normals.size(), 1u);
  EXPECT_EQ(s.meshes_with_normals[0], "mesh 0 primitive 0, 1 triangle");
  std::string info = describe_scene(s);
  EXPECT_NE(info.find("shading normals: 1 primitive with NORMAL, the rest flat\nnormals: mesh 0 primitive 0, 1 triangle"),
            std::string::npos)
      << info;
  // At a hit the normal is interpolated by the barycentrics and normalized.
  Hit h;
  h.triangle = 0;
  h.ng = Vec3(0, 0, 1);
  h.b0 = 0.2f, h.b1 = 0.3f, h.b2 = 0.5f;
  Vec3 ns = s.shading_normal(h);
  EXPECT_NEAR(ns.x, 1 / std::sqrt(5.0), 1e-6);
  h.triangle = 1;
  EXPECT_EQ(s.shading_normal(h), h.ng);
}

// A mirrored node (negative determinant) swaps corners 1 and 2 of the
// triangle; the corner normals follow them.
TEST(ShadingNormalsReader, MirroredNodeKeepsCornerNormalsWithTheirCorners) {
  std::string dir = testing::scratch_dir("normals-mirrored");
  testing::GltfText g;
  g.primitives.push_back({{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)},
                          {Vec3(0, 0, 1), Vec3(1, 0, 1), Vec3(0, 1, 1)}, 0});
  g.node_extra = "\"scale\":[1,1,-1],";
  g.write(dir + "/n.gltf");
  Scene s = read_gltf(dir + "/n.gltf");
  ASSERT_EQ(s.vertex_normals.size(), 1u);
  for (int k = 0; k < 3; ++k) {
    // p[k]'s normal: (p.x, p.y, -1) normalized (z flipped by the mirror).
    const Vec3& p = s.triangles[0].p[size_t(k)];
    Vec3 want = normalize(Vec3(p.x, p.y, -1));
    const Vec3& got = s.vertex_normals[0].n[size_t(k)];
    EXPECT_NEAR(got.x, want.x, 1e-6) << k;
    EXPECT_NEAR(got.y, want.y, 1e-6) << k;
    EXPECT_NEAR(got.z, want.z, 1e-6) << k;
  }
}

std::string read_error(const std::string& path) {
  try {
    read_gltf(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ShadingNormalsReader, ZeroLengthNonFiniteAndMiscountedNormalsAreRefused) {
  std::string dir = testing::scratch_dir("normals-bad");
  const std::vector<Vec3> tri = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  testing::GltfText g;
  g.primitives.push_back({tri, {Vec3(0, 0, 1), Vec3(0, 0, 1), Vec3(0, 0, 0)}, 0});
  g.write(dir + "/zero.gltf");
  EXPECT_EQ(read_error(dir + "/zero.gltf"),
            dir + "/zero.gltf: accessor 1, element 2: normal (0, 0, 0) is of zero length");
  g.primitives[0].normals[1] = Vec3(0, std::nanf(""), 1);
  g.primitives[0].normals[2] = Vec3(0, 0, 1);
  g.write(dir + "/nan.gltf");
  EXPECT_EQ(read_error(dir + "/nan.gltf"), dir + "/nan.gltf: accessor 1, element 1: normal (0, nan, 1) is not finite");
  g.primitives[0].normals = {Vec3(0, 0, 1), Vec3(0, 0, 1)};
  g.write(dir + "/short.gltf");
  EXPECT_EQ(read_error(dir + "/short.gltf"),
            dir + "/short.gltf: mesh 0 primitive 0's NORMAL has 2 elements, its POSITION 3");
  // The command line says it in one line and exits 2.
  testing::CliResult r = testing::run_cli("info " + dir + "/zero.gltf");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("normal (0, 0, 0) is of zero length"), std::string::npos) << r.output;
}

// A sparse NORMAL accessor: base values from a buffer view, one element
// substituted (glTF 2.0 section 3.6.2.3).
TEST(ShadingNormalsReader, SparseNormalAccessor) {
  std::string dir = testing::scratch_dir("normals-sparse");
  // Buffer: positions (36 bytes), base normals (36 bytes, all +z), the
  // sparse index 1 (1 byte, padded to 4), its value (1, 0, 0).
  std::vector<float> f = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 1};
  std::vector<unsigned char> bytes(f.size() * 4);
  std::memcpy(bytes.data(), f.data(), bytes.size());
  bytes.insert(bytes.end(), {1, 0, 0, 0});
  float value[3] = {3, 0, 0};
  unsigned char vb[12];
  std::memcpy(vb, value, 12);
  bytes.insert(bytes.end(), vb, vb + 12);
  std::string json =
      std::string("{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"mesh\":0}],") +
      "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0,\"NORMAL\":1}}]}]," +
      "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\"}," +
      "{\"bufferView\":1,\"componentType\":5126,\"count\":3,\"type\":\"VEC3\",\"sparse\":{\"count\":1," +
      "\"indices\":{\"bufferView\":2,\"componentType\":5121},\"values\":{\"bufferView\":3}}}]," +
      "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":36},{\"buffer\":0,\"byteOffset\":36,\"byteLength\":36}," +
      "{\"buffer\":0,\"byteOffset\":72,\"byteLength\":1},{\"buffer\":0,\"byteOffset\":76,\"byteLength\":12}]," +
      "\"buffers\":[{\"byteLength\":" + std::to_string(bytes.size()) +
      ",\"uri\":\"data:application/octet-stream;base64," + testing::base64(bytes) + "\"}]}";
  std::ofstream(dir + "/sparse.gltf") << json;
  Scene s = read_gltf(dir + "/sparse.gltf");
  ASSERT_EQ(s.vertex_normals.size(), 1u);
  EXPECT_EQ(s.vertex_normals[0].n[0], Vec3(0, 0, 1));
  EXPECT_EQ(s.vertex_normals[0].n[1], Vec3(1, 0, 0));  // substituted, normalized from (3, 0, 0)
  EXPECT_EQ(s.vertex_normals[0].n[2], Vec3(0, 0, 1));
}

// The generator writes NORMAL for the Cornell scene's glass ball (its
// vertices' directions from the centre) and for nothing else.
TEST(ShadingNormalsReader, CornellGlassBallIsSmoothTheRestFlat) {
  Scene s = read_gltf(testing::source_path("scenes/cornell.gltf"));
  ASSERT_EQ(s.vertex_normals.size(), s.triangles.size());
  ASSERT_EQ(s.meshes_with_normals.size(), 1u);
  size_t smooth = 0;
  for (size_t t = 0; t < s.triangles.size(); ++t) {
    bool glass = s.material(int32_t(t)).kind == MaterialKind::Glass;
    EXPECT_EQ(!s.vertex_normals[t].flat(), glass) << "triangle " << t;
    smooth += s.vertex_normals[t].flat() ? 0 : 1;
    if (!glass) continue;
    const Vec3 centre(0.42f, 0.091f, 0.11f);  // scenes/generate_scenes.cpp
    for (int k = 0; k < 3; ++k) {
      Vec3 radial = normalize(s.triangles[t].p[size_t(k)] - centre);
      EXPECT_GT(dot(radial, s.vertex_normals[t].n[size_t(k)]), 0.9999f);
    }
  }
  EXPECT_EQ(smooth, 320u);
}

// Renders ----------------------------------------------------------------------

// A floor and a lamp written twice: without NORMAL and with NORMAL equal to
// the face normals (under a rotating, non-uniformly scaling node, so the
// normals pass through the inverse transpose): the same pixels, bit for bit.
TEST(ShadingNormalsRender, FlatMeshWithFaceNormalsIsBitIdentical) {
  std::string dir = testing::scratch_dir("normals-flat");
  auto scene_file = [&](bool with_normals) {
    testing::GltfText g;
    std::vector<Vec3> floor = {Vec3(-2, 0, -2), Vec3(-2, 0, 2), Vec3(2, 0, 2), Vec3(-2, 0, -2), Vec3(2, 0, 2),
                               Vec3(2, 0, -2)};
    std::vector<Vec3> lamp = {Vec3(-0.5f, 1, -0.5f), Vec3(0.5f, 1, -0.5f), Vec3(0.5f, 1, 0.5f)};
    std::vector<Vec3> tilted = {Vec3(-1, 0.1f, 0), Vec3(0, 0.6f, 0.3f), Vec3(0, 0.1f, 1)};  // a slanted panel
    Vec3 n_tilted = normalize(cross(tilted[1] - tilted[0], tilted[2] - tilted[0]));
    g.primitives.push_back({floor, with_normals ? std::vector<Vec3>(6, Vec3(0, 1, 0)) : std::vector<Vec3>(), 0});
    g.primitives.push_back({lamp, with_normals ? std::vector<Vec3>(3, Vec3(0, -1, 0)) : std::vector<Vec3>(), 1});
    g.primitives.push_back({tilted, with_normals ? std::vector<Vec3>(3, n_tilted) : std::vector<Vec3>(), 0});
    g.materials += R"(,{"pbrMetallicRoughness":{"baseColorFactor":[0,0,0,1],"metallicFactor":0},"emissiveFactor":[1,1,1],
                      "extensions":{"KHR_materials_emissive_strength":{"emissiveStrength":5}}})";
    g.node_extra = "\"rotation\":[0.1,0.2,0.05,0.97339611],\"scale\":[1.3,0.7,1.1],";
    g.camera_node = R"({"camera":0,"translation":[0,3,3],"rotation":[-0.3826834,0,0,0.9238795]})";
    std::string path = dir + (with_normals ? "/with.gltf" : "/without.gltf");
    g.write(path);
    return path;
  };
  std::string without = scene_file(false), with = scene_file(true);
  Scene a = read_gltf(without), b = read_gltf(with);
  ASSERT_EQ(b.meshes_with_normals.size(), 3u);
  ASSERT_EQ(b.vertex_normals.size(), b.triangles.size());
  for (const VertexNormals& vn : b.vertex_normals) EXPECT_TRUE(vn.flat());
  auto render = [](const Scene& s, bool photons) {
    Bvh bvh(s.triangles, s.degenerate);
    EmitterTable emitters = build_emitter_table(s);
    RenderContext ctx{s, bvh, emitters, s.cameras[0], 24, 16};
    if (!photons) {
      PathTracerSettings pt;
      pt.spp = 8;
      pt.quiet = true;
      PathTracerStats stats;
      return render_path_traced(ctx, pt, &stats).rgb;
    }
    SppmSettings sp;
    sp.photons_per_pass = 3000;
    SppmRenderer r(ctx, sp);
    for (int i = 0; i < 4; ++i) r.run_iteration();
    return r.image().rgb;
  };
  for (bool photons : {false, true}) {
    std::vector<float> pa = render(a, photons), pb = render(b, photons);
    double sum = 0;
    for (float v : pa) sum += v;
    EXPECT_GT(sum, 0.0) << "the lamp lights the floor";
    EXPECT_TRUE(pa == pb) << (photons ? "ups" : "pt") << " differs with NORMAL = face normals";
  }
}

// The smooth diffuse sphere ------------------------------------------------

// The terminator scene (tests/smooth_scenes.h): a panel lit only by a
// coarse smooth diffuse sphere (80 triangles) whose facet before it is lit at
// grazing incidence; 32 x 32 pixels. Regions: the panel's pixels in
// kBands bands across the slot, from its open end (band 0) to the lit
// facet's edge (band 3), 0.05 in from the panel's edges (more than R_0,
// so no disc reaches past the panel).
constexpr int kSphereSize = 32, kBands = 4;

struct Regions {
  std::vector<int> of;  // per pixel: its band, or -1
  std::vector<int> pixels;
};

Regions panel_regions(const testing::TerminatorScene& t, const Bvh& bvh) {
  Regions r;
  r.of.assign(size_t(kSphereSize * kSphereSize), -1);
  r.pixels.assign(kBands, 0);
  const Real margin = Real(0.05), L = testing::TerminatorScene::kPanelLength;
  const Real W = testing::TerminatorScene::kPanelHalfWidth;
  for (int y = 0; y < kSphereSize; ++y)
    for (int x = 0; x < kSphereSize; ++x) {
      Hit hit;
      Ray ray = camera_ray(t.camera, kSphereSize, kSphereSize, Real(x) + Real(0.5), Real(y) + Real(0.5));
      if (!bvh.intersect(ray, &hit) || t.scene.material_of[size_t(hit.triangle)] != t.panel) continue;
      Vec3 rel = hit.p - t.centre;
      double u = (dot(rel, t.up) - (t.top - L + margin)) / double(L - 2 * margin);
      if (u < 0 || u >= 1 || std::abs(dot(rel, t.side)) > W - margin) continue;
      int band = int(u * kBands);
      r.of[size_t(y * kSphereSize + x)] = band;
      ++r.pixels[size_t(band)];
    }
  return r;
}

// Per band: the mean over its pixels (the red channel: the scene is grey)
// and the standard error of that mean.
struct RegionStats {
  std::vector<double> mean, se;
  double panel_mean = 0, panel_se = 0;  // over every band's pixels
};

double panel_mean(const Image& im, const Regions& regions) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < regions.of.size(); ++i) {
    if (regions.of[i] < 0) continue;
    sum += im.rgb[3 * i];
    ++n;
  }
  return n > 0 ? sum / n : 0.0;
}

// pt: one render of 512 paths per pixel; a band's standard error from its
// pixels' own (render/pt/batch_standard_error.h, 16 batches each), the
// pixels being independent.
const RegionStats& terminator_pt() {
  static const RegionStats st = [] {
    testing::TerminatorScene t = testing::terminator_scene();
    Bvh bvh(t.scene.triangles, t.scene.degenerate);
    EmitterTable emitters = build_emitter_table(t.scene);
    RenderContext ctx{t.scene, bvh, emitters, t.camera, kSphereSize, kSphereSize};
    Regions regions = panel_regions(t, bvh);
    PathTracerSettings pt;
    pt.spp = 512;
    pt.seed = 1;
    pt.quiet = true;
    PathTracerStats stats;
    Image im = render_path_traced(ctx, pt, &stats);
    RegionStats r;
    r.mean.assign(kBands, 0);
    r.se.assign(kBands, 0);
    for (size_t i = 0; i < regions.of.size(); ++i) {
      int b = regions.of[i];
      if (b < 0) continue;
      r.mean[size_t(b)] += im.rgb[3 * i];
      r.se[size_t(b)] += double(im.sigma[3 * i]) * double(im.sigma[3 * i]);
    }
    for (int b = 0; b < kBands; ++b) {
      r.mean[size_t(b)] /= regions.pixels[size_t(b)];
      r.se[size_t(b)] = std::sqrt(r.se[size_t(b)]) / regions.pixels[size_t(b)];
    }
    r.panel_mean = panel_mean(im, regions);
    double v = 0;
    int n = 0;
    for (size_t i = 0; i < regions.of.size(); ++i) {
      if (regions.of[i] < 0) continue;
      v += double(im.sigma[3 * i]) * double(im.sigma[3 * i]);
      ++n;
    }
    r.panel_se = std::sqrt(v) / n;
    return r;
  }();
  return st;
}

// SPPM (UPS): 8 independent runs (seeds) of 8 iterations of 50000 photons;
// a band's standard error from the spread of its 8 run means.
RegionStats terminator_sppm(bool correction) {
  testing::TerminatorScene t = testing::terminator_scene();
  Bvh bvh(t.scene.triangles, t.scene.degenerate);
  EmitterTable emitters = build_emitter_table(t.scene);
  RenderContext ctx{t.scene, bvh, emitters, t.camera, kSphereSize, kSphereSize};
  ctx.photon_adjoint_correction = correction;
  Regions regions = panel_regions(t, bvh);
  const int runs = 8;
  std::vector<std::vector<double>> band(runs, std::vector<double>(kBands, 0));
  std::vector<double> means;
  RegionStats r;
  for (int k = 0; k < runs; ++k) {
    SppmSettings sp;
    sp.photons_per_pass = 50000;
    sp.initial_radius = 0.03;  // the panel is 0.7 long: a twentieth of a band's length
    sp.seed = uint64_t(k + 11);
    SppmRenderer renderer(ctx, sp);
    for (int i = 0; i < 8; ++i) renderer.run_iteration();
    Image im = renderer.image();
    for (size_t i = 0; i < regions.of.size(); ++i) {
      int b = regions.of[i];
      if (b >= 0) band[size_t(k)][size_t(b)] += im.rgb[3 * i] / regions.pixels[size_t(b)];
    }
    means.push_back(panel_mean(im, regions));
  }
  double m2 = 0;
  for (double m : means) r.panel_mean += m / runs;
  for (double m : means) m2 += (m - r.panel_mean) * (m - r.panel_mean);
  r.panel_se = std::sqrt(m2 / (runs - 1) / runs);
  r.mean.assign(kBands, 0);
  r.se.assign(kBands, 0);
  for (int b = 0; b < kBands; ++b) {
    double m = 0, m2 = 0;
    for (const auto& run : band) m += run[size_t(b)] / runs;
    for (const auto& run : band) m2 += (run[size_t(b)] - m) * (run[size_t(b)] - m);
    r.mean[size_t(b)] = m;
    r.se[size_t(b)] = std::sqrt(m2 / (runs - 1) / runs);
  }
  return r;
}

struct Agreement {
  double mean_ratio = 0, mean_z = 0;  // SPPM / pt over the panel's bands, and its z
  std::vector<double> ratio, z;
  double worst_z = 0;
};

// z = (SPPM - pt) / sqrt(se_SPPM^2 + se_pt^2) per band.
Agreement agreement(const RegionStats& pt, const RegionStats& sppm) {
  Agreement a;
  a.mean_ratio = pt.panel_mean > 0 ? sppm.panel_mean / pt.panel_mean : 0.0;
  double se_mean = std::sqrt(pt.panel_se * pt.panel_se + sppm.panel_se * sppm.panel_se);
  a.mean_z = se_mean > 0 ? (sppm.panel_mean - pt.panel_mean) / se_mean : 0.0;
  for (size_t i = 0; i < pt.mean.size(); ++i) {
    double se = std::sqrt(pt.se[i] * pt.se[i] + sppm.se[i] * sppm.se[i]);
    a.ratio.push_back(pt.mean[i] > 0 ? sppm.mean[i] / pt.mean[i] : 0.0);
    a.z.push_back(se > 0 ? (sppm.mean[i] - pt.mean[i]) / se : 0.0);
    a.worst_z = std::max(a.worst_z, std::abs(a.z.back()));
  }
  return a;
}

void print_agreement(const char* what, const Agreement& a) {
  std::printf("terminator scene, %s: SPPM / pt panel mean %.4f (z %.2f); per band (open end first) ratio/z:", what,
              a.mean_ratio, a.mean_z);
  for (size_t i = 0; i < a.z.size(); ++i) std::printf(" %.3f/%.2f", a.ratio[i], a.z[i]);
  std::printf("\n");
}

// The comparison: every band and the panel's mean within 4 standard
// errors, and that mean within 5 %. (Its standard error here is about 2 %,
// so 1 % is not resolved by this budget; against 208896 paths per pixel,
// 400 runs of 8 x 50000 photons give 1.006 +- 0.002 at this R_0, the
// radius's bias, and 400 of 16 x 50000 at R_0 0.015 give 0.999 +- 0.002,
// every band within 2 standard errors, notes/equations.md.)
bool consistent(const Agreement& a) {
  return a.worst_z < 4 && std::abs(a.mean_z) < 4 && std::abs(a.mean_ratio - 1) < 0.05;
}

TEST(ShadingNormalsRender, SmoothDiffuseSphereSppmAgreesWithPathTracer) {
  Agreement a = agreement(terminator_pt(), terminator_sppm(true));
  print_agreement("with the adjoint correction", a);
  EXPECT_NEAR(a.mean_ratio, 1.0, 0.05);
  EXPECT_LT(std::abs(a.mean_z), 4.0);
  for (size_t i = 0; i < a.z.size(); ++i) EXPECT_LT(std::abs(a.z[i]), 4.0) << "band " << i;
  EXPECT_TRUE(consistent(a));
}

// The same comparison without the correction (photons scattered as eye
// paths): facets the terminator crosses, dark by n_s, send photons by n_g,
// and the bands below the lit facet come out 30-40 % brighter than pt, by
// many standard errors (measured: z 2.4, 5.2, 10.5, -0.9).
TEST(ShadingNormalsRender, SmoothDiffuseSphereWithoutTheCorrectionDisagrees) {
  Agreement a = agreement(terminator_pt(), terminator_sppm(false));
  print_agreement("without the adjoint correction", a);
  EXPECT_FALSE(consistent(a)) << "the comparison must fail without the correction";
  EXPECT_GT(a.worst_z, 6.0);
}

// The adjoint kernel at one smooth surface: a floor whose shading normal
// leans 37 degrees towards +x everywhere (corner normals (0.6, 0.8, 0)),
// lit from above, inside a far room that catches every scattered photon.
// An eye sees a Lambertian surface equally bright from every direction on
// its side (render/bsdf.h), so at every point of the floor the light leaving
// into a direction and into its mirror image about the y-z plane is the
// same: the photons the floor scatters must carry the same power towards
// +x as towards -x, whatever n_s. Without the adjoint correction (photons
// scattered as eye paths, about n_s) far more goes towards +x.
double scattered_flux_ratio(bool correction) {
  Scene scene;
  uint32_t floor = testing::add_material(scene, diffuse(0.5));
  uint32_t room = testing::add_material(scene, diffuse(0.5));
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(1.0)));
  testing::add_quad(scene, Vec3(-2, 0, -2), Vec3(-2, 0, 2), Vec3(2, 0, 2), Vec3(2, 0, -2), floor);
  const Vec3 lean(0.6f, 0.8f, 0);
  scene.vertex_normals = {VertexNormals{{lean, lean, lean}}, VertexNormals{{lean, lean, lean}}};
  testing::add_room(scene, Vec3(-60, -1, -60), Vec3(60, 60, 60), room);
  Real h = Real(0.3);
  add_quad(scene, Vec3(-h, 2, -h), Vec3(h, 2, -h), Vec3(h, 2, h), Vec3(-h, 2, h), lamp);
  testing::pad_normals(scene);
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  Camera camera = look_at(Vec3(0, 1, -3), Vec3(0, 0, 0), Vec3(0, 1, 0), 40);
  RenderContext ctx{scene, bvh, emitters, camera, 4, 4};
  ctx.photon_adjoint_correction = correction;
  const int max_depth = 2;
  std::vector<Real> u(size_t(photon_path_dimension(max_depth)));
  Rng rng(8, 0);
  double plus = 0, minus = 0;
  PhotonPath path;
  for (int n = 0; n < 100000; ++n) {
    for (Real& x : u) x = rng.uniform();
    trace_photon_path(ctx, u.data(), max_depth, &path);
    if (path.deposits.size() != 2 || path.deposits[0].p.y != 0) continue;  // the floor, then anywhere
    (path.deposits[1].p.x > path.deposits[0].p.x ? plus : minus) += path.deposits[1].flux.r;
  }
  return minus > 0 ? plus / minus : 0.0;
}

TEST(ShadingNormalsRender, PhotonsLeaveASmoothLambertianSurfaceAsTheEyeSeesIt) {
  double with = scattered_flux_ratio(true), without = scattered_flux_ratio(false);
  std::printf("flux scattered towards +x / -x: with the adjoint correction %.4f, without %.4f (eye: 1)\n", with, without);
  EXPECT_NEAR(with, 1.0, 0.03);
  EXPECT_GT(std::abs(without - 1.0), 0.2) << "the switch shows what the correction does";
}

// The smooth mirror sphere ----------------------------------------------------

// A mirror sphere (radius 1 at the origin, 320 triangles, reflectance 0.9)
// and a square emitter (half side 1, L_e = 2) in the plane z = 4 facing it;
// the camera at (0, 0, 3) looks at the sphere, the emitter behind it. Along
// the middle pixel row, each pixel's value is the share of its 16 x 16
// sub-pixel rays that, reflected by the true sphere, meet the emitter,
// times 0.9 * 2: the pixel traced through the mesh must match it.
TEST(ShadingNormalsRender, SmoothMirrorSphereReflectsTheEmitterWhereOpticsPutsIt) {
  auto mirror_row = [](bool smooth, std::vector<double>* traced, std::vector<double>* optics) {
    Scene scene;
    uint32_t ball = testing::add_material(scene, testing::mirror(Rgb(0.9)));
    uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(2.0)));
    testing::add_sphere(scene, 2, 1, Vec3(0, 0, 0), ball, smooth);
    add_quad(scene, Vec3(-1, -1, 4), Vec3(-1, 1, 4), Vec3(1, 1, 4), Vec3(1, -1, 4), lamp);
    testing::pad_normals(scene);
    Camera camera = look_at(Vec3(0, 0, 3), Vec3(0, 0, 0), Vec3(0, 1, 0), 30);
    Bvh bvh(scene.triangles, scene.degenerate);
    EmitterTable emitters = build_emitter_table(scene);
    const int size = 64, sub = 16;
    RenderContext ctx{scene, bvh, emitters, camera, size, size};
    PathTracerSettings settings;
    PathTracerStats stats;
    Rng rng(1, 0);
    traced->assign(size, 0);
    optics->assign(size, 0);
    for (int x = 0; x < size; ++x)
      for (int i = 0; i < sub; ++i)
        for (int j = 0; j < sub; ++j) {
          Ray ray = camera_ray(camera, size, size, Real(x) + (Real(i) + Real(0.5)) / sub,
                               Real(size / 2) + (Real(j) + Real(0.5)) / sub);
          (*traced)[size_t(x)] += path_radiance(ctx, ray, settings, rng, &stats).r / (sub * sub);
          // The true sphere: |o + t d| = 1, nearer root; reflect about p itself.
          double o[3] = {ray.o.x, ray.o.y, ray.o.z}, d[3] = {ray.d.x, ray.d.y, ray.d.z};
          double b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2], c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - 1;
          if (b * b - c < 0) continue;
          double t = -b - std::sqrt(b * b - c), p[3], r[3];
          for (int k = 0; k < 3; ++k) p[k] = o[k] + t * d[k];
          double dn = d[0] * p[0] + d[1] * p[1] + d[2] * p[2];
          for (int k = 0; k < 3; ++k) r[k] = d[k] - 2 * dn * p[k];
          if (!(r[2] > 0)) continue;
          double s = (4 - p[2]) / r[2], hx = p[0] + s * r[0], hy = p[1] + s * r[1];
          if (std::abs(hx) < 1 && std::abs(hy) < 1) (*optics)[size_t(x)] += 0.9 * 2.0 / (sub * sub);
        }
  };
  std::vector<double> traced, optics;
  mirror_row(true, &traced, &optics);
  int lit = 0;
  double worst = 0;
  for (size_t x = 0; x < traced.size(); ++x) {
    lit += optics[x] > 0 ? 1 : 0;
    worst = std::max(worst, std::abs(traced[x] - optics[x]));
    if (optics[x] == 1.8) {
      EXPECT_NEAR(traced[x], 1.8, 1.8 * 1e-5) << "pixel " << x << ": inside the image, L = 0.9 * 2";
    }
    EXPECT_NEAR(traced[x], optics[x], 0.15 * 1.8) << "pixel " << x;
  }
  EXPECT_GT(lit, 12) << "the reflected emitter spans this many pixels of the row";
  // Shaded flat, the same mesh breaks the image up: this check can tell.
  std::vector<double> flat, unused;
  mirror_row(false, &flat, &unused);
  double worst_flat = 0;
  for (size_t x = 0; x < flat.size(); ++x) worst_flat = std::max(worst_flat, std::abs(flat[x] - optics[x]));
  std::printf("mirror sphere row: worst pixel error smooth %.4f, flat %.4f (of 1.8)\n", worst, worst_flat);
  EXPECT_GT(worst_flat, 0.15 * 1.8);
}

// The smooth glass sphere's caustic ------------------------------------------

// A smooth glass sphere (320 triangles, radius 0.4) above a floor, a lamp
// up and to its left: the caustic falls on the floor to the right of the
// sphere. The summed radiance of the floor pixels within 0.3 of its
// centre, pt against SPPM (UPS), each over 4 seeds, agree within 4
// standard errors and 8 % (measured: SPPM / pt 0.954 in luminance, 1.6
// standard errors). That shortfall is noise: over 16 SPPM runs (8 of pt)
// SPPM / pt is 1.012 +- 0.025 at this R_0, 0.991 +- 0.016 at R_0 0.015
// (96 iterations), 1.009 +- 0.023 at R_0 0.06, and 0.999 +- 0.012 for the
// flat sphere: no trend with R_0, no radius bias to resolve.
TEST(ShadingNormalsRender, GlassSphereCausticCarriesTheSamePowerInBoth) {
  Scene scene;
  uint32_t floor = testing::add_material(scene, diffuse(0.6));
  Material glass;
  glass.kind = MaterialKind::Glass;
  uint32_t ball = testing::add_material(scene, glass);
  uint32_t lamp = testing::add_material(scene, diffuse(0.0, Rgb(40.0)));
  const Vec3 centre(0, Real(0.45), 0);
  testing::add_sphere(scene, 2, Real(0.4), centre, ball, true);
  add_quad(scene, Vec3(-3, 0, -3), Vec3(-3, 0, 3), Vec3(3, 0, 3), Vec3(3, 0, -3), floor);
  const Vec3 lamp_centre(-1.0f, 2.0f, 0);
  Real h = Real(0.15);
  add_quad(scene, lamp_centre + Vec3(-h, 0, -h), lamp_centre + Vec3(h, 0, -h), lamp_centre + Vec3(h, 0, h),
           lamp_centre + Vec3(-h, 0, h), lamp);
  testing::pad_normals(scene);
  Vec3 dir = centre - lamp_centre;
  Vec3 caustic = centre + dir * (-centre.y / dir.y);
  Camera camera = look_at(Vec3(2.2f, 2.0f, -1.6f), caustic, Vec3(0, 1, 0), 40);
  const int size = 32;
  Bvh bvh(scene.triangles, scene.degenerate);
  EmitterTable emitters = build_emitter_table(scene);
  RenderContext ctx{scene, bvh, emitters, camera, size, size};
  // The region: pixels whose centre ray first meets the floor within 0.3 of the caustic.
  std::vector<int> region;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      Hit hit;
      if (!bvh.intersect(camera_ray(camera, size, size, Real(x) + Real(0.5), Real(y) + Real(0.5)), &hit)) continue;
      if (scene.material_of[size_t(hit.triangle)] == floor && length(hit.p - caustic) < Real(0.3))
        region.push_back(y * size + x);
    }
  ASSERT_GT(region.size(), 20u);
  auto region_sum = [&](const Image& im) {
    double sum = 0;
    for (int i : region) sum += Rgb(im.rgb[size_t(3 * i)], im.rgb[size_t(3 * i + 1)], im.rgb[size_t(3 * i + 2)]).luminance();
    return sum;
  };
  auto mean_se = [](const std::vector<double>& v, double* se) {
    double m = 0, m2 = 0;
    for (double x : v) m += x / double(v.size());
    for (double x : v) m2 += (x - m) * (x - m);
    *se = std::sqrt(m2 / double(v.size() - 1) / double(v.size()));
    return m;
  };
  std::vector<double> pt, sppm;
  for (int seed = 0; seed < 4; ++seed) {
    // pt only where it is needed: the region's pixels, 4096 jittered paths each.
    PathTracerSettings s;
    PathTracerStats stats;
    double sum = 0;
    for (int i : region) {
      Rng rng(uint64_t(seed + 1), uint64_t(i));
      Rgb L;
      for (int k = 0; k < 4096; ++k) {
        Real jx = rng.uniform(), jy = rng.uniform();
        L += path_radiance(ctx, camera_ray(camera, size, size, Real(i % size) + jx, Real(i / size) + jy), s, rng, &stats);
      }
      sum += (L / 4096.0).luminance();
    }
    pt.push_back(sum);
    SppmSettings sp;
    sp.photons_per_pass = 20000;
    sp.initial_radius = 0.03;  // a tenth of the region's radius: little of the caustic blurs out of it
    sp.seed = uint64_t(seed + 21);
    SppmRenderer r(ctx, sp);
    for (int i = 0; i < 48; ++i) r.run_iteration();
    sppm.push_back(region_sum(r.image()));
  }
  // The plain floor, lit directly, for scale: the caustic must stand out.
  double se_pt, se_sppm;
  double m_pt = mean_se(pt, &se_pt), m_sppm = mean_se(sppm, &se_sppm);
  double se = std::sqrt(se_pt * se_pt + se_sppm * se_sppm);
  std::printf("glass caustic region (%zu pixels): pt %.4f +- %.4f, sppm %.4f +- %.4f, ratio %.4f\n", region.size(),
              m_pt, se_pt, m_sppm, se_sppm, m_sppm / m_pt);
  EXPECT_LT(std::abs(m_sppm - m_pt), 4 * se);
  EXPECT_NEAR(m_sppm / m_pt, 1.0, 0.08);
}

}  // namespace
}  // namespace ps
