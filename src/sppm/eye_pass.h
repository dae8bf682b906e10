// SPPM phase 1, the eye pass ("distributed ray tracing", Section 3): one
// jittered camera ray per pixel, followed through mirror and glass by
// sampling, ending in a hit point at the first diffuse surface. Emission
// met on the way (seen directly or through specular bounces) is kept per
// pixel: photons never carry it to the eye.
#pragma once

#include <cstdint>
#include <vector>

#include "hitpoints/hit_point.h"
#include "render/render_context.h"

namespace ps {

class JsonObject;

struct EyePass {
  std::vector<HitPoint> hit_points;      // at most one per pixel, in pixel order
  std::vector<int32_t> hit_point_of_pixel;  // index into hit_points, or -1
  std::vector<Rgb> emission;             // per pixel: emission seen this iteration
  uint64_t rays = 0;
};

// The eye passes' counters over a run (--stats, notes/formats.md).
struct EyePassCounters {
  uint64_t rays = 0;
  uint64_t hit_points = 0;  // summed over iterations
};
void count_eye_pass(const EyePass& pass, EyePassCounters* counters);
// Adds hit_points and eye_rays.
void add_counters(const EyePassCounters& counters, JsonObject* out);

// Deterministic in (seed, iteration): pixel (x, y) draws from its own stream.
// max_depth bounds the specular bounces before the ray is given up.
EyePass trace_eye_pass(const RenderContext& ctx, uint64_t seed, int64_t iteration, int max_depth);
// The same into *pass, replacing its contents and reusing its memory (the
// renderer's loop: no allocation once the first iteration has run).
void trace_eye_pass(const RenderContext& ctx, uint64_t seed, int64_t iteration, int max_depth, EyePass* pass);

}  // namespace ps
