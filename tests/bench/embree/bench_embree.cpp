// bench_embree SCENE.gltf [--rays N] [--runs K] [--split K]
//
// The comparison of issue 13: Embree 3 (Debian's libembree-dev, when it is
// installed; never a dependency of the build or of make test), single-
// threaded, closest hit (rtcIntersect1) on the very rays of bench_trace
// (bench_rays.h), and the share of rays whose hit names another triangle
// than the BVH's (Embree's test is not watertight and has no tie rule, so
// a few differ on shared edges). Prints one line:
//   scene=<name> triangles=<n> embree_build_s=<x> rays=<N> mrays_per_s_median=<x>
//   mrays_per_s_runs=<a,...> hit_share=<x> other_triangle_share=<x>
#include <embree3/rtcore.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "../bench_rays.h"
#include "geometry/bvh.h"

namespace ps {
namespace {

int run(int argc, char** argv) {
  bench::Options opt = bench::parse_options(argc, argv);
  Scene scene = bench::load_scene(opt);
  std::vector<Ray> rays = bench::make_rays(scene, size_t(opt.rays));

  // The traceable triangles only, as in the BVH; primitive k is triangle number[k].
  std::vector<uint32_t> number;
  for (size_t t = 0; t < scene.triangles.size(); ++t) {
    if (bench::traceable(scene, t)) number.push_back(uint32_t(t));
  }
  auto build_start = std::chrono::steady_clock::now();
  RTCDevice device = rtcNewDevice("threads=1");
  if (!device) throw RunError("Embree: no device");
  RTCScene rtc_scene = rtcNewScene(device);
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * number.size()));
  auto* indices = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), number.size()));
  for (size_t k = 0; k < number.size(); ++k) {
    for (size_t v = 0; v < 3; ++v) {
      const Vec3& p = scene.triangles[number[k]].p[v];
      vertices[9 * k + 3 * v + 0] = p.x;
      vertices[9 * k + 3 * v + 1] = p.y;
      vertices[9 * k + 3 * v + 2] = p.z;
      indices[3 * k + v] = unsigned(3 * k + v);
    }
  }
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(rtc_scene, geometry);
  rtcReleaseGeometry(geometry);
  rtcCommitScene(rtc_scene);
  double build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - build_start).count();

  std::vector<int32_t> hit_triangle(rays.size(), -1);
  std::printf("scene=%s triangles=%zu embree_build_s=%.4f rays=%zu", bench::scene_name(opt.scene).c_str(),
              scene.triangles.size(), build_s, rays.size());
  bench::time_runs(rays.size(), opt.runs, [&] {
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    for (size_t i = 0; i < rays.size(); ++i) {
      const Ray& r = rays[i];
      RTCRayHit rh{};
      rh.ray.org_x = r.o.x;
      rh.ray.org_y = r.o.y;
      rh.ray.org_z = r.o.z;
      rh.ray.dir_x = r.d.x;
      rh.ray.dir_y = r.d.y;
      rh.ray.dir_z = r.d.z;
      rh.ray.tnear = r.tmin;
      rh.ray.tfar = r.tmax;
      rh.ray.mask = 0xFFFFFFFFu;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(rtc_scene, &context, &rh);
      hit_triangle[i] = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1 : int32_t(number[rh.hit.primID]);
    }
  });
  Bvh bvh(scene.triangles, scene.degenerate);
  size_t hits = 0, other = 0;
  for (size_t i = 0; i < rays.size(); ++i) {
    Hit h;
    bvh.intersect(rays[i], &h);
    hits += hit_triangle[i] >= 0 ? 1 : 0;
    other += hit_triangle[i] != h.triangle ? 1 : 0;
  }
  std::printf(" hit_share=%.4f other_triangle_share=%.6f\n", double(hits) / double(rays.size()),
              double(other) / double(rays.size()));
  rtcReleaseScene(rtc_scene);
  rtcReleaseDevice(device);
  return 0;
}

}  // namespace
}  // namespace ps

int main(int argc, char** argv) {
  try {
    return ps::run(argc, argv);
  } catch (const ps::InputError& e) {
    std::fprintf(stderr, "bench_embree: %s\n", e.what());
    return 2;
  } catch (const ps::RunError& e) {
    std::fprintf(stderr, "bench_embree: %s\n", e.what());
    return 1;
  }
}
