// The glTF reader on real Khronos samples (tests/data/gltf-samples/SOURCES.md)
// and on hand-made files (tests/data/README.md) whose expected numbers are worked
// out by hand in the comments beside each check.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "scene/gltf_reader.h"
#include "scene/scene_summary.h"
#include "util/error.h"

namespace ps {
namespace {

std::string data_path(const std::string& name) {
  return std::string(PHOTONSHOOT_SOURCE_DIR) + "/tests/data/" + name;
}

std::string sample_path(const std::string& name) {
  return data_path("gltf-samples/" + name + ".gltf");
}

bool has_warning(const Scene& scene, const std::string& part) {
  for (const std::string& w : scene.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

int count_warnings(const Scene& scene, const std::string& part) {
  int n = 0;
  for (const std::string& w : scene.warnings) n += w.find(part) != std::string::npos ? 1 : 0;
  return n;
}

std::string all_warnings(const Scene& scene) {
  std::string s;
  for (const std::string& w : scene.warnings) s += "  " + w + "\n";
  return s;
}

// The message check_renderable throws, or "" when it accepts the scene.
std::string renderable_error(const Scene& scene, int camera) {
  try {
    check_renderable(scene, camera);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_near(const Vec3& got, const Vec3& want, double tolerance = 1e-5) {
  EXPECT_NEAR(got.x, want.x, tolerance) << "x";
  EXPECT_NEAR(got.y, want.y, tolerance) << "y";
  EXPECT_NEAR(got.z, want.z, tolerance) << "z";
}

// The value of line "<key>: <number>" in a describe_scene text.
double summary_number(const std::string& summary, const std::string& key) {
  size_t at = summary.find("\n" + key + ": ");
  if (at == std::string::npos) return NAN;
  return std::stod(summary.substr(at + key.size() + 3));
}

// --- Khronos samples --------------------------------------------------------

struct SampleCase {
  const char* name;
  size_t triangles;
  const char* refusal;  // what check_renderable must say
};

// gtest names the case by this instead of dumping its bytes.
void PrintTo(const SampleCase& c, std::ostream* os) { *os << c.name; }

class GltfSample : public testing::TestWithParam<SampleCase> {};

TEST_P(GltfSample, ReadsWithTheExpectedTriangleCountAndIsRefusedForRendering) {
  const SampleCase& c = GetParam();
  std::string path = sample_path(c.name);
  Scene scene = read_gltf(path);
  EXPECT_EQ(scene.triangles.size(), c.triangles);
  EXPECT_EQ(scene.material_of.size(), scene.triangles.size());
  EXPECT_EQ(scene.degenerate.size(), scene.triangles.size());
  for (uint8_t d : scene.degenerate) EXPECT_EQ(d, 0);
  for (uint32_t m : scene.material_of) EXPECT_LT(m, scene.materials.size());
  std::string refusal = renderable_error(scene, 0);
  EXPECT_EQ(refusal, path + ": " + c.refusal);
}

const char* const kNoCamera = "no camera: the default scene has no perspective camera";
const char* const kNoEmitter = "no emitter: no material with a nonzero emissiveFactor is used by any triangle";

// Counts from each file's index accessors: 3, 36, 36, 3 (used twice), 6 in
// scene 1, 3, 6 and 36 indices, or 3 vertices without indices.
INSTANTIATE_TEST_SUITE_P(
    Khronos, GltfSample,
    testing::Values(SampleCase{"Triangle", 1, kNoCamera}, SampleCase{"TriangleWithoutIndices", 1, kNoCamera},
                    SampleCase{"Box", 12, kNoCamera}, SampleCase{"BoxTextured", 12, kNoCamera},
                    SampleCase{"SimpleMeshes", 2, kNoCamera}, SampleCase{"MultipleScenes", 2, kNoCamera},
                    SampleCase{"AnimatedTriangle", 1, kNoCamera}, SampleCase{"Cameras", 2, kNoEmitter},
                    SampleCase{"SimpleSparseAccessor", 12, kNoCamera}),
    [](const testing::TestParamInfo<SampleCase>& info) { return std::string(info.param.name); });

TEST(GltfSamples, TriangleGetsTheDefaultMaterialWithAWarning) {
  Scene scene = read_gltf(sample_path("Triangle"));
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].kind, MaterialKind::Diffuse);
  EXPECT_EQ(scene.materials[0].albedo, Rgb(0.8));
  EXPECT_TRUE(has_warning(scene, "without a material")) << all_warnings(scene);
  // Its single triangle, straight from the buffer: (0,0,0) (1,0,0) (0,1,0).
  expect_near(scene.triangles[0].p[1], Vec3(1, 0, 0), 0);
  expect_near(scene.triangles[0].p[2], Vec3(0, 1, 0), 0);
}

TEST(GltfSamples, BoxIsTheUnitCubeWithOutwardWindingAndARoughMetalMaterial) {
  Scene scene = read_gltf(sample_path("Box"));
  for (const Triangle& t : scene.triangles) {
    Vec3 centroid = (t.p[0] + t.p[1] + t.p[2]) / Real(3);
    // Counter-clockwise seen from outside: the normal points away from the centre.
    EXPECT_GT(dot(triangle_normal(t), centroid), 0);
    for (const Vec3& p : t.p) {
      EXPECT_NEAR(std::abs(p.x), 0.5, 1e-6);
      EXPECT_NEAR(std::abs(p.y), 0.5, 1e-6);
      EXPECT_NEAR(std::abs(p.z), 0.5, 1e-6);
    }
  }
  // Box's material gives baseColorFactor only: metallic and roughness take
  // the spec's default 1, a rough metal, mapped to a mirror with a warning.
  ASSERT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(scene.materials[0].kind, MaterialKind::Mirror);
  EXPECT_NEAR(scene.materials[0].albedo.r, 0.8, 1e-6);
  EXPECT_EQ(scene.materials[0].albedo.g, 0);
  EXPECT_TRUE(has_warning(scene, "rough metal rendered as a perfect mirror")) << all_warnings(scene);
}

TEST(GltfSamples, BoxTexturedSaysTexturesAreIgnored) {
  Scene scene = read_gltf(sample_path("BoxTextured"));
  EXPECT_EQ(count_warnings(scene, "textures are ignored"), 1) << all_warnings(scene);
}

TEST(GltfSamples, SimpleMeshesInstancesOneMeshTwice) {
  Scene scene = read_gltf(sample_path("SimpleMeshes"));
  ASSERT_EQ(scene.triangles.size(), 2u);
  // Node 1 is node 0's mesh translated by (1, 0, 0).
  for (int k = 0; k < 3; ++k) expect_near(scene.triangles[1].p[k], scene.triangles[0].p[k] + Vec3(1, 0, 0), 0);
}

TEST(GltfSamples, MultipleScenesReadsTheDefaultSceneOne) {
  Scene scene = read_gltf(sample_path("MultipleScenes"));
  ASSERT_EQ(scene.triangles.size(), 2u);
  // Scene 1's quad: indices 1 3 2 make the second triangle (1,0,0) (1,1,0) (0,1,0).
  expect_near(scene.triangles[1].p[1], Vec3(1, 1, 0), 0);
}

TEST(GltfSamples, AnimatedTriangleRendersItsRestPose) {
  Scene scene = read_gltf(sample_path("AnimatedTriangle"));
  EXPECT_TRUE(has_warning(scene, "animations are ignored")) << all_warnings(scene);
}

TEST(GltfSamples, CamerasHasOnePerspectiveAndOneOrthographicCamera) {
  Scene scene = read_gltf(sample_path("Cameras"));
  ASSERT_EQ(scene.cameras.size(), 1u);
  EXPECT_EQ(scene.orthographic_cameras, 1);
  const Camera& c = scene.cameras[0];
  expect_near(c.position, Vec3(0.5, 0.5, 3), 1e-6);
  expect_near(c.forward, Vec3(0, 0, -1), 1e-6);
  expect_near(c.up, Vec3(0, 1, 0), 1e-6);
  expect_near(c.right, Vec3(1, 0, 0), 1e-6);
  EXPECT_FLOAT_EQ(c.yfov, 0.7f);
  EXPECT_FLOAT_EQ(c.aspect_ratio, 1.0f);
}

TEST(GltfSamples, SimpleSparseAccessorMovesVerticesEightTenAndTwelve) {
  Scene scene = read_gltf(sample_path("SimpleSparseAccessor"));
  ASSERT_EQ(scene.triangles.size(), 12u);
  // The base positions are a 7 x 2 grid: vertex i at (i, 0, 0), vertex 7 + i
  // at (i, 1, 0). The sparse part sets vertex 8 to (1,2,0), 10 to (3,3,0),
  // 12 to (5,4,0). Indices: triangle 0 is 0 8 7, triangle 2 is 1 9 8,
  // triangle 4 is 2 10 9, triangle 9 is 4 5 12.
  expect_near(scene.triangles[0].p[1], Vec3(1, 2, 0), 0);
  expect_near(scene.triangles[0].p[2], Vec3(0, 1, 0), 0);
  expect_near(scene.triangles[2].p[1], Vec3(2, 1, 0), 0);  // vertex 9: not replaced
  expect_near(scene.triangles[4].p[1], Vec3(3, 3, 0), 0);
  expect_near(scene.triangles[9].p[2], Vec3(5, 4, 0), 0);
}

// --- hand-made files --------------------------------------------------------

TEST(GltfReader, NodeHierarchyComposesParentTranslationWithChildRotationScaleAndMatrix) {
  Scene scene = read_gltf(data_path("hierarchy.gltf"));
  ASSERT_EQ(scene.triangles.size(), 2u);
  // Local triangle (0,0,0) (1,0,0) (0,1,0). Child 1: scale (2,1,1) first,
  // then 90 deg about +z ((x,y) -> (-y,x)), then the parent's (10,0,0):
  // (1,0,0) -> (2,0,0) -> (0,2,0) -> (10,2,0); (0,1,0) -> (0,1,0) -> (-1,0,0) -> (9,0,0).
  expect_near(scene.triangles[0].p[0], Vec3(10, 0, 0));
  expect_near(scene.triangles[0].p[1], Vec3(10, 2, 0));
  expect_near(scene.triangles[0].p[2], Vec3(9, 0, 0));
  // Child 2's column-major matrix: x -> (1,0,0), y -> (0.5,3,0), translation
  // (0,0,5); then the parent's (10,0,0).
  expect_near(scene.triangles[1].p[0], Vec3(10, 0, 5));
  expect_near(scene.triangles[1].p[1], Vec3(11, 0, 5));
  expect_near(scene.triangles[1].p[2], Vec3(10.5, 3, 5));
}

TEST(GltfReader, MirroringTransformKeepsTheFrontSide) {
  Scene scene = read_gltf(data_path("negative_scale.gltf"));
  ASSERT_EQ(scene.triangles.size(), 3u);
  // The local triangle faces +z. Mirroring in x keeps it facing +z, and so
  // does the rotation scale (-1,-1,1); the plain copy faces +z as well.
  for (const Triangle& t : scene.triangles) {
    Vec3 n = triangle_normal(t);
    EXPECT_GT(n.z, 0);
    EXPECT_EQ(n.x, 0);
    EXPECT_EQ(n.y, 0);
  }
  // det < 0: vertices 1 and 2 swapped, (0,0,0) (0,1,0) (-1,0,0).
  expect_near(scene.triangles[0].p[1], Vec3(0, 1, 0), 0);
  expect_near(scene.triangles[0].p[2], Vec3(-1, 0, 0), 0);
  // det > 0 with two negative scales: file order kept, (0,0,4) (-1,0,4) (0,-1,4).
  expect_near(scene.triangles[2].p[1], Vec3(-1, 0, 4), 0);
  expect_near(scene.triangles[2].p[2], Vec3(0, -1, 4), 0);
}

TEST(GltfReader, TrianglesAreNumberedInTraversalOrderAndDegenerateOnesKeepTheirNumber) {
  Scene scene = read_gltf(data_path("numbering.gltf"));
  // Triangle k of this file starts at (k, 0, 0). Walk: root node 2 (mesh 0:
  // triangle, LINES, triangle), its children 3 (mesh 1: a collinear triangle,
  // then a triangle) and 1 (mesh 2), then root node 0 (mesh 3: LINES,
  // triangle, TRIANGLE_STRIP).
  ASSERT_EQ(scene.triangles.size(), 6u);
  for (size_t k = 0; k < scene.triangles.size(); ++k) {
    EXPECT_EQ(scene.triangles[k].p[0], Vec3(Real(k), 0, 0)) << "triangle " << k;
    EXPECT_EQ(scene.degenerate[k], k == 2 ? 1 : 0) << "triangle " << k;
  }
  EXPECT_TRUE(has_warning(scene, "2 primitives of mode 1 (LINES) skipped")) << all_warnings(scene);
  EXPECT_TRUE(has_warning(scene, "1 primitive of mode 5 (TRIANGLE_STRIP) skipped")) << all_warnings(scene);
  EXPECT_TRUE(has_warning(scene, "1 degenerate triangle skipped for tracing")) << all_warnings(scene);
  // One default material shared by every primitive, one warning for it.
  EXPECT_EQ(scene.materials.size(), 1u);
  EXPECT_EQ(count_warnings(scene, "without a material"), 1);
}

TEST(GltfReader, MaterialsMapToDiffuseMirrorGlassAndEmitterWithoutWarnings) {
  Scene scene = read_gltf(data_path("materials.gltf"));
  ASSERT_EQ(scene.triangles.size(), 5u);
  EXPECT_TRUE(scene.warnings.empty()) << all_warnings(scene);
  ASSERT_EQ(scene.materials.size(), 5u);
  for (uint32_t t = 0; t < 5; ++t) EXPECT_EQ(scene.material_of[t], t);

  const Material& diffuse = scene.materials[0];
  EXPECT_EQ(diffuse.kind, MaterialKind::Diffuse);
  EXPECT_EQ(diffuse.albedo, Rgb(0.2, 0.4, 0.6));
  EXPECT_FALSE(diffuse.is_emitter());
  EXPECT_FALSE(diffuse.double_sided);

  const Material& mirror = scene.materials[1];
  EXPECT_EQ(mirror.kind, MaterialKind::Mirror);
  EXPECT_EQ(mirror.albedo, Rgb(0.9, 0.8, 0.7));

  const Material& glass = scene.materials[2];
  EXPECT_EQ(glass.kind, MaterialKind::Glass);
  EXPECT_FLOAT_EQ(glass.ior, 1.33f);

  // emissiveFactor (1, 0.5, 0.25) times emissiveStrength 8.
  const Material& lamp = scene.materials[3];
  EXPECT_EQ(lamp.kind, MaterialKind::Diffuse);
  EXPECT_EQ(lamp.emission, Rgb(8, 4, 2));
  EXPECT_TRUE(lamp.double_sided);
  EXPECT_EQ(lamp.name, "lamp");

  EXPECT_EQ(scene.materials[4].kind, MaterialKind::Glass);
  EXPECT_FLOAT_EQ(scene.materials[4].ior, 1.5f);  // KHR_materials_ior's default
}

TEST(GltfReader, ApproximatedMaterialsSayWhatTheyBecome) {
  Scene scene = read_gltf(data_path("material_approximations.gltf"));
  const std::vector<Material>& m = scene.materials;
  ASSERT_EQ(m.size(), 13u);
  std::string w = all_warnings(scene);

  EXPECT_EQ(m[0].kind, MaterialKind::Mirror);  // metallic 1, roughness 0.5
  EXPECT_TRUE(has_warning(scene, "material 0 \"rough metal\": rough metal rendered as a perfect mirror")) << w;
  EXPECT_EQ(m[1].kind, MaterialKind::Mirror);  // metallicFactor omitted: 1
  EXPECT_EQ(m[1].albedo, Rgb(0.5));
  EXPECT_TRUE(has_warning(scene, "material 1 \"bare base colour\": rough metal")) << w;
  EXPECT_EQ(m[2].kind, MaterialKind::Mirror);  // nothing given: white rough metal
  EXPECT_EQ(m[2].albedo, Rgb(1));
  EXPECT_EQ(m[3].kind, MaterialKind::Diffuse);  // metallic 0.3
  EXPECT_TRUE(has_warning(scene, "material 3 \"partial metal\": metallicFactor 0.3 below 0.5 rendered as diffuse")) << w;
  EXPECT_EQ(m[4].albedo, Rgb(1, 0.5, 0));  // (1.5, 0.5, -0.1) clamped
  EXPECT_TRUE(has_warning(scene, "material 4 \"too bright\": baseColorFactor (1.5, 0.5, -0.1) clamped")) << w;
  EXPECT_EQ(m[5].kind, MaterialKind::Glass);
  EXPECT_EQ(m[6].kind, MaterialKind::Glass);  // transmission 0.7
  EXPECT_TRUE(has_warning(scene, "material 6 \"partial glass\": transmissionFactor 0.7 rendered as full transmission")) << w;
  EXPECT_EQ(count_warnings(scene, "glass without KHR_materials_volume is thin-walled"), 1) << w;
  EXPECT_EQ(m[7].kind, MaterialKind::Diffuse);  // transmission 0.2
  EXPECT_TRUE(has_warning(scene, "material 7 \"faint transmission\": transmissionFactor 0.2 below 0.5 ignored")) << w;
  EXPECT_EQ(count_warnings(scene, "textures are ignored"), 1) << w;  // materials 8 and 9
  EXPECT_TRUE(has_warning(scene, "material extension KHR_materials_clearcoat is ignored")) << w;
  EXPECT_TRUE(has_warning(scene, "alphaMode BLEND is ignored")) << w;
  EXPECT_EQ(m[12].name, "default");  // the primitive without a material
  EXPECT_EQ(m[12].albedo, Rgb(0.8));
  EXPECT_EQ(count_warnings(scene, "without a material"), 1) << w;
}

TEST(GltfReader, CameraOrientationFollowsItsRotatedNodes) {
  Scene scene = read_gltf(data_path("camera_rotated.gltf"));
  ASSERT_EQ(scene.cameras.size(), 2u);
  const Camera& c = scene.cameras[0];
  // Rig: T(1,2,3) R_y(90 deg) S(2); camera node: T(0,0,1) R_x(30 deg).
  // Position: (1,2,3) + R_y (0,0,2) = (1,2,3) + (2,0,0).
  expect_near(c.position, Vec3(3, 2, 3));
  // R_x(30) takes -z to (0, sin 30, -cos 30) and +y to (0, cos 30, sin 30);
  // R_y(90) takes (x, y, z) to (z, y, -x). The scale 2 is ignored.
  const Real s = std::sqrt(Real(3)) / 2;
  expect_near(c.forward, Vec3(-s, 0.5, 0));
  expect_near(c.up, Vec3(0.5, s, 0));
  expect_near(c.right, Vec3(0, 0, -1));  // forward x up
  EXPECT_FLOAT_EQ(c.yfov, 0.6f);
  EXPECT_FLOAT_EQ(c.aspect_ratio, 1.5f);
  EXPECT_EQ(c.name, "tilted");
  // The second camera, in node order: no aspectRatio, so 0.
  expect_near(scene.cameras[1].forward, Vec3(0, 0, -1), 0);
  EXPECT_EQ(scene.cameras[1].aspect_ratio, 0);
}

TEST(GltfReader, CheckRenderableAcceptsACameraAndAnEmitterAndNamesAMissingCamera) {
  std::string path = data_path("camera_rotated.gltf");
  Scene scene = read_gltf(path);
  EXPECT_EQ(renderable_error(scene, 0), "");
  EXPECT_EQ(renderable_error(scene, 1), "");
  EXPECT_EQ(renderable_error(scene, 2), path + ": camera 2 does not exist (the scene has 2 perspective cameras)");
  EXPECT_EQ(renderable_error(scene, -1), path + ": camera -1 does not exist (the scene has 2 perspective cameras)");
}

TEST(GltfReader, OrthographicOnlySceneReadsButCannotBeRendered) {
  std::string path = data_path("orthographic_only.gltf");
  Scene scene = read_gltf(path);
  EXPECT_EQ(scene.triangles.size(), 1u);
  EXPECT_TRUE(scene.cameras.empty());
  EXPECT_EQ(scene.orthographic_cameras, 1);
  EXPECT_EQ(renderable_error(scene, 0),
            path + ": " + kNoCamera + " (1 orthographic camera is not supported)");
}

TEST(GltfReader, DegenerateEmitterDoesNotMakeASceneRenderable) {
  std::string path = data_path("no_emitter.gltf");
  Scene scene = read_gltf(path);
  ASSERT_EQ(scene.triangles.size(), 2u);
  EXPECT_EQ(scene.degenerate[1], 1);  // the collinear emitting triangle
  EXPECT_TRUE(scene.materials[scene.material_of[1]].is_emitter());
  EXPECT_EQ(renderable_error(scene, 0), path + ": " + kNoEmitter);
}

TEST(GltfReader, SparseAccessorWithoutBufferViewStartsFromZeros) {
  Scene scene = read_gltf(data_path("sparse_zero_base.gltf"));
  ASSERT_EQ(scene.triangles.size(), 1u);
  // Base: three zero vertices; sparse entries set 1 and 2.
  EXPECT_EQ(scene.triangles[0].p[0], Vec3(0, 0, 0));
  EXPECT_EQ(scene.triangles[0].p[1], Vec3(1, 0, 0));
  EXPECT_EQ(scene.triangles[0].p[2], Vec3(0, 1, 0));
  EXPECT_EQ(scene.degenerate[0], 0);
}

// A binary glTF: 12-byte header, a JSON chunk and a BIN chunk, each padded
// to 4 bytes (glTF 2.0 section 4.4).
void write_glb(const std::string& path, std::string json, const std::vector<float>& floats) {
  while (json.size() % 4) json += ' ';
  std::vector<unsigned char> bin(floats.size() * 4);
  std::memcpy(bin.data(), floats.data(), bin.size());
  auto u32 = [](std::ofstream& out, uint32_t v) {
    for (int b = 0; b < 4; ++b) out.put(char((v >> (8 * b)) & 0xff));
  };
  std::ofstream out(path, std::ios::binary);
  u32(out, 0x46546C67);  // "glTF"
  u32(out, 2);
  u32(out, uint32_t(12 + 8 + json.size() + 8 + bin.size()));
  u32(out, uint32_t(json.size()));
  u32(out, 0x4E4F534A);  // "JSON"
  out.write(json.data(), std::streamsize(json.size()));
  u32(out, uint32_t(bin.size()));
  u32(out, 0x004E4942);  // "BIN"
  out.write(reinterpret_cast<const char*>(bin.data()), std::streamsize(bin.size()));
}

TEST(GltfReader, ReadsBinaryGltf) {
  std::string path = testing::TempDir() + "photonshoot_triangle.glb";
  write_glb(path,
            R"({"asset":{"version":"2.0"},"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"translation":[0,0,2]}],)"
            R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
            R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}],)"
            R"("bufferViews":[{"buffer":0,"byteLength":36}],"buffers":[{"byteLength":36}]})",
            {0, 0, 0, 1, 0, 0, 0, 1, 0});
  Scene scene = read_gltf(path);
  ASSERT_EQ(scene.triangles.size(), 1u);
  EXPECT_EQ(scene.triangles[0].p[1], Vec3(1, 0, 2));
}

TEST(SceneSummary, ListsTrianglesMaterialsEmittedPowerAndCameras) {
  std::string summary = describe_scene(read_gltf(data_path("materials.gltf")));
  EXPECT_NE(summary.find("triangles: 5\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("triangles degenerate: 0\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("bounds min: 0 0 0\nbounds max: 1 1 0\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("material 3: \"lamp\" diffuse, albedo 0.5 0.5 0.5, emission 8 4 2, double-sided, triangles 1"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("material 2: \"glass\" glass, ior 1.33"), std::string::npos) << summary;
  EXPECT_EQ(summary_number(summary, "emitting triangles"), 1);
  // The lamp: area 1/2, L_e (8,4,2), two sides: pi * 1/2 * 2 * luminance(8,4,2)
  // = pi * (0.2126 * 8 + 0.7152 * 4 + 0.0722 * 2) = pi * 4.706.
  EXPECT_NEAR(summary_number(summary, "emitted power"), 3.14159265 * 4.706, 1e-4);
  EXPECT_NE(summary.find("warnings: 0\n"), std::string::npos) << summary;

  std::string cameras = describe_scene(read_gltf(data_path("camera_rotated.gltf")));
  EXPECT_NE(cameras.find("cameras: 2 perspective, 0 orthographic"), std::string::npos) << cameras;
  // yfov 0.6 rad = 34.3775 deg.
  EXPECT_NE(cameras.find("yfov 34.3775 deg, aspect ratio 1.5"), std::string::npos) << cameras;
}

TEST(SceneSummary, ReportsDegenerateTrianglesAndWarnings) {
  Scene scene = read_gltf(data_path("numbering.gltf"));
  std::string summary = describe_scene(scene);
  EXPECT_EQ(summary_number(summary, "triangles traced"), 5);
  EXPECT_EQ(summary_number(summary, "triangles degenerate"), 1);
  EXPECT_EQ(summary_number(summary, "warnings"), double(scene.warnings.size()));
  EXPECT_NE(summary.find("warning: 1 degenerate triangle skipped for tracing"), std::string::npos) << summary;
}

// info prints the file's names escaped (issue 26, defect 22): they used to
// go out raw, so a material named with ESC [31m coloured the terminal, a
// BEL rang it and CR LF forged a line. Control characters, C1 controls
// (U+0080-U+009F, which some terminals obey), the quote and the backslash
// are written C style; other UTF-8 stays as it is.
TEST(SceneSummary, NamesFromTheFileArePrintedEscaped) {
  Scene scene;
  scene.path = "scene.gltf";
  Material m;
  m.name = "\x1b[31mred\x07\r\nmaterial 9: \"forged\" \\ \xc2\x9b" "2J \xc3\xa9t\xc3\xa9 \x7f";
  scene.materials.push_back(m);
  Camera camera;
  camera.name = "cam\tera\x1b";
  scene.cameras.push_back(camera);
  scene.warnings.push_back("material 0 \"a\x1b" "b\xc2\x85" "c\" is approximated");
  const std::string summary = describe_scene(scene);
  EXPECT_NE(summary.find("material 0: \"\\x1b[31mred\\x07\\r\\nmaterial 9: \\\"forged\\\" \\\\ \\u009b2J "
                         "\xc3\xa9t\xc3\xa9 \\x7f\" diffuse"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("camera 0: \"cam\\tera\\x1b\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("warning: material 0 \"a\\x1bb\\u0085c\" is approximated\n"), std::string::npos) << summary;
  for (unsigned char c : summary) EXPECT_TRUE(c == '\n' || (c >= 0x20 && c != 0x7f)) << int(c);
  EXPECT_EQ(summary.find("\xc2\x9b"), std::string::npos);
  EXPECT_EQ(summary.find("\xc2\x85"), std::string::npos);
}

}  // namespace
}  // namespace ps
