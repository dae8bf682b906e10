// The random streams of notes/formats.md, "Random streams": the generator
// against published reference outputs, and each stage's seeding as the
// notes state it, rebuilt here from the notes and compared with what the
// stage drew (the golden runs, tests/golden/, rest on both).
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "cornell_fixture.h"
#include "math/rng.h"
#include "metropolis/mutation.h"
#include "metropolis/mutation_adaptation.h"
#include "render/bsdf.h"
#include "render/pt/path_tracer.h"
#include "sppm/eye_pass.h"
#include "sppm/metropolis_shooter.h"
#include "sppm/path_targets.h"
#include "sppm/photon_gather.h"
#include "sppm/photon_path.h"
#include "sppm/uniform_photon_pass.h"

namespace ps {
namespace {

using testing::cornell;

// The stream tags of the notes, spelled as the notes spell them: ASCII
// bytes read as a big-endian number.
uint64_t ascii_tag(const char* s) {
  uint64_t v = 0;
  for (; *s; ++s) v = (v << 8) | uint64_t(uint8_t(*s));
  return v;
}

bool same_bits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// pcg32-demo of pcg-c-basic (O'Neill), pcg32_srandom_r(&rng, 42u, 54u),
// round 1, "32bit:" line (also pcg-cpp's test-high/expected/check-pcg32.out).
TEST(RandomStreams, Pcg32MatchesThePublishedReferenceOutputsForSeed42Stream54) {
  Rng rng(42, 54);
  const uint32_t published[6] = {0xa15c02b7u, 0x7b47f409u, 0xba1d3330u, 0x83d2f293u, 0xbfa4784bu, 0xcbed606eu};
  for (uint32_t expect : published) EXPECT_EQ(rng.next_u32(), expect);
}

// uniform(): the top 24 bits times 2^-24; uniform_double(): two outputs,
// the first the high word, the top 53 of the 64 bits times 2^-53.
TEST(RandomStreams, FloatsAreMadeFromTheTopBitsOfTheOutputsAsTheNotesSay) {
  Rng a(42, 54);
  EXPECT_EQ(a.uniform(), float(0xa15c02) / 16777216.0f);
  EXPECT_EQ(a.uniform(), float(0x7b47f4) / 16777216.0f);
  EXPECT_EQ(a.uniform(), float(0xba1d33) / 16777216.0f);  // odd: the 24th bit counts
  Rng b(42, 54);
  const uint64_t bits = (uint64_t(0xa15c02b7u) << 32 | 0x7b47f409u) >> 11;
  EXPECT_EQ(b.uniform_double(), double(bits) / 9007199254740992.0);
  EXPECT_EQ(b.next_u32(), 0xba1d3330u);  // it took exactly two outputs
  // The largest output gives the largest float below 1, never 1.
  EXPECT_LT(float(0xffffffu) * 0x1p-24f, 1.0f);
}

// mix_seed(a, b) = SplitMix64's finalizer of a * 0x9E3779B97F4A7C15 + b +
// 0x632BE59BD9B4E019: with b cancelling the constant it is the k-th output
// of SplitMix64 seeded with 0 (Vigna's splitmix64.c), published values.
TEST(RandomStreams, MixSeedIsTheSplitMix64FinalizerWithThePublishedOutputs) {
  const uint64_t cancel = 0 - 0x632BE59BD9B4E019ULL;
  EXPECT_EQ(mix_seed(1, cancel), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(mix_seed(2, cancel), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(mix_seed(3, cancel), 0x06C45D188009454FULL);
}

// Eye pass, iteration i, pixel p = y W + x: Rng(mix_seed(seed, i), p), its
// first two uniform() the jitter (x + jx, y + jy). A first hit on a
// diffuse surface is the hit point, so the jitter shows in its position.
TEST(RandomStreams, EyePassJitterComesFromTheDocumentedPixelStream) {
  const RenderContext& ctx = cornell().ctx;
  const uint64_t seed = 7;
  for (int64_t iteration : {1, 2}) {
    const EyePass pass = trace_eye_pass(ctx, seed, iteration, 16);
    int checked = 0;
    for (int y = 0; y < ctx.height; ++y) {
      for (int x = 0; x < ctx.width; ++x) {
        const uint64_t p = uint64_t(y) * uint64_t(ctx.width) + uint64_t(x);
        Rng rng(mix_seed(seed, uint64_t(iteration)), p);
        const Real jx = rng.uniform(), jy = rng.uniform();
        Hit hit;
        if (!ctx.bvh.intersect(camera_ray(ctx.camera, ctx.width, ctx.height, Real(x) + jx, Real(y) + jy), &hit))
          continue;
        if (ctx.scene.material(hit.triangle).is_specular()) continue;
        const int32_t j = pass.hit_point_of_pixel[p];
        ASSERT_GE(j, 0);
        const Vec3& q = pass.hit_points[size_t(j)].p;
        EXPECT_TRUE(same_bits(q.x, hit.p.x) && same_bits(q.y, hit.p.y) && same_bits(q.z, hit.p.z))
            << "iteration " << iteration << " pixel " << x << "," << y;
        ++checked;
      }
    }
    EXPECT_GT(checked, ctx.width * ctx.height / 2);
  }
}

// Path tracer: Rng(seed, p) with the run seed unmixed; the spp paths of a
// pixel follow one another in that one stream, each starting with its jitter.
TEST(RandomStreams, PathTracerPixelsDrawFromOneUnmixedStreamEach) {
  const RenderContext& ctx = cornell().ctx;
  PathTracerSettings s;
  s.spp = 2;
  s.max_depth = 4;
  s.seed = 7;
  s.quiet = true;
  PathTracerStats stats;
  const Image image = render_path_traced(ctx, s, &stats);
  for (int y = 0; y < ctx.height; y += 5) {
    for (int x = 0; x < ctx.width; x += 3) {
      Rng rng(s.seed, uint64_t(y) * uint64_t(ctx.width) + uint64_t(x));
      Rgb sum;
      for (int k = 0; k < s.spp; ++k) {
        const Real jx = rng.uniform(), jy = rng.uniform();
        sum += path_radiance(ctx, camera_ray(ctx.camera, ctx.width, ctx.height, Real(x) + jx, Real(y) + jy), s, rng,
                             &stats);
      }
      const Rgb mean = sum / double(s.spp);
      EXPECT_EQ(image.pixel(x, y)[0], float(mean.r)) << x << "," << y;
      EXPECT_EQ(image.pixel(x, y)[2], float(mean.b)) << x << "," << y;
    }
  }
}

// The hit points of iteration 1 and their kd-tree at one radius.
struct Gather {
  EyePass eye;
  HitPointKdTree tree;
  Gather(const RenderContext& ctx, Real radius) : eye(trace_eye_pass(ctx, 7, 1, 16)) {
    std::vector<Vec3> positions;
    for (const HitPoint& hp : eye.hit_points) positions.push_back(hp.p);
    tree.build(positions, std::vector<Real>(positions.size(), radius));
  }
};

// UPS pass of iteration i: one Rng(mix_seed(seed ^ tag("photons"), i), 0);
// path k takes the uniform() draws k D .. k D + D - 1 as its u.
TEST(RandomStreams, UniformPassPathsTakeConsecutiveVectorsOfTheDocumentedPassStream) {
  const RenderContext& ctx = cornell().ctx;
  const Gather g(ctx, Real(0.1));
  const int max_depth = 16, paths = 60;
  const int64_t iteration = 2;
  PhotonSums pass, rebuilt;
  pass.reset(g.eye.hit_points.size());
  rebuilt.reset(g.eye.hit_points.size());
  UniformPassCounters counters;
  uniform_photon_pass(ctx, 7, iteration, paths, max_depth, g.eye.hit_points, g.tree, Real(0.1), &pass, &counters);

  Rng rng(mix_seed(7 ^ ascii_tag("photons"), uint64_t(iteration)), 0);
  std::vector<Real> u(size_t(photon_path_dimension(max_depth)));
  PhotonPath path;
  for (int k = 0; k < paths; ++k) {
    for (Real& v : u) v = rng.uniform();
    trace_photon_path(ctx, u.data(), max_depth, &path);
    record_photon_path(path, 1.0, g.eye.hit_points, g.tree, ctx.scene, &rebuilt);
  }
  double counted = 0;
  for (size_t j = 0; j < pass.M.size(); ++j) {
    EXPECT_EQ(pass.M[j], rebuilt.M[j]) << j;
    EXPECT_EQ(pass.phi[j].r, rebuilt.phi[j].r) << j;
    counted += pass.M[j];
  }
  EXPECT_GT(counted, 0);  // the comparison saw photons
}

// A chain pass's sums against the ones rebuilt from the notes, hit point by
// hit point and bit for bit; returns the photons counted.
double expect_same_sums(const PhotonSums& pass, const PhotonSums& rebuilt) {
  double counted = 0;
  for (size_t j = 0; j < pass.M.size(); ++j) {
    EXPECT_EQ(pass.M[j], rebuilt.M[j]) << j;
    EXPECT_TRUE(pass.phi[j] == rebuilt.phi[j]) << j;
    counted += pass.M[j];
  }
  return counted;
}

// The chain's numbers as its trace reads them (metropolis/
// candidate_numbers.h), rebuilt from the notes: number j is made when the
// trace first asks for it, in index order; below the state's prefix the
// state's u[j] moved by one 32-bit draw (mutation.h), from it on (and for
// a uniform candidate, prefix 0) one uniform().
struct MadeWhenRead final : PrimarySampleSource {
  Rng& rng;
  const std::vector<Real>* state;  // null: a uniform candidate
  size_t prefix;
  double d;  // the mutation size
  std::vector<Real> u;
  explicit MadeWhenRead(Rng& r, const std::vector<Real>* s = nullptr, size_t p = 0, double size = kInitialMutationSize)
      : rng(r), state(s), prefix(p), d(size) {}
  const Real* block(int first, int count) override {
    while (u.size() < size_t(first + count)) {
      Real v;
      const size_t j = u.size();
      mutate_prefix_and_resample_rest(rng, d, state ? state->data() + j : nullptr, &v, j < prefix ? 1 : 0, 1);
      u.push_back(v);
    }
    return u.data() + first;
  }
};

// The chain (rapt, ours): one Rng(mix_seed(seed, tag("chain")), 0) for the
// whole run. Its first state is the first visible candidate drawn from it,
// each candidate one uniform() per number its trace reads; the first step
// then draws its uniform companion y the same way, and (y invisible)
// mutates the state, one draw per number the proposal's trace reads, and
// draws U for the acceptance. The state after the step is recorded: its
// photons must be the pass's.
TEST(RandomStreams, ChainStartsFromTheFirstVisibleVectorOfTheDocumentedChainStream) {
  const RenderContext& ctx = cornell().ctx;
  const Real radius(0.004);
  const Gather g(ctx, radius);
  const int max_depth = 16;
  MetropolisSettings settings;
  settings.exchange = ExchangeRule::paper;  // a visible y becomes the state, no draw
  MetropolisShooter shooter(ctx, PhotonShooting::rapt, settings, max_depth, 7);
  PhotonSums pass, rebuilt;
  pass.reset(g.eye.hit_points.size());
  rebuilt.reset(g.eye.hit_points.size());
  shooter.run_pass(1, 1, g.eye.hit_points, std::vector<Real>(g.eye.hit_points.size(), radius), g.tree, radius, &pass);

  Rng rng(mix_seed(7, ascii_tag("chain")), 0);
  PhotonPath path;
  auto trace = [&](MadeWhenRead& numbers) {
    trace_photon_path(ctx, numbers, max_depth, &path);
    return visible_under_gather_radii(path, g.eye.hit_points, g.tree);
  };
  uint64_t tries = 0;
  MadeWhenRead x(rng);
  do {
    x.u.clear();
    ++tries;
  } while (!trace(x));
  EXPECT_EQ(shooter.counters().initialization_candidates, tries);
  MadeWhenRead y(rng);
  const std::vector<Real>* state = &x.u;
  MadeWhenRead mutated(rng, &x.u, x.u.size());
  if (trace(y)) {
    state = &y.u;
  } else {
    const bool visible = trace(mutated);
    rng.uniform_double();  // the acceptance test: RAPT's F is 0 or 1, so it decides nothing
    if (visible) state = &mutated.u;
  }
  MadeWhenRead replay(rng);
  replay.u = *state;
  trace_photon_path(ctx, replay, max_depth, &path);
  ASSERT_EQ(replay.u.size(), state->size());  // the state's trace read only its own numbers
  record_photon_path(path, 1.0, g.eye.hit_points, g.tree, ctx.scene, &rebuilt);
  EXPECT_GT(expect_same_sums(pass, rebuilt), 0);
}

// A whole chain pass rebuilt from the notes, step by step: after the first
// state, each step draws its uniform companion y (one uniform() per number
// its trace reads); a visible y becomes the state (--exchange paper, no
// draw); else the state is mutated, number j made when the proposal's
// trace first reads it, in index order: below the state's prefix (the
// numbers its own trace read) the state's u[j] moved with the current size
// d, from the prefix on **a fresh uniform()**; then one U for the
// acceptance, and d adapts (MutationAdaptation). Every step records the
// state. The pass's sums must be the rebuilt ones bit for bit, over
// hundreds of steps of which many proposals read past their state's
// prefix. (Issue 24, part 5: the end-to-end half of
// ReplicaExchangeChain.MutationDrawsTheNumbersAfterThePrefixFresh.)
TEST(RandomStreams, ChainPassIsTheDocumentedStreamStepByStep) {
  const RenderContext& ctx = cornell().ctx;
  const Real radius(0.01);
  const Gather g(ctx, radius);
  const int max_depth = 16, steps = 400;
  MetropolisSettings settings;
  settings.exchange = ExchangeRule::paper;
  MetropolisShooter shooter(ctx, PhotonShooting::rapt, settings, max_depth, 7);
  PhotonSums pass, rebuilt;
  pass.reset(g.eye.hit_points.size());
  rebuilt.reset(g.eye.hit_points.size());
  shooter.run_pass(1, steps, g.eye.hit_points, std::vector<Real>(g.eye.hit_points.size(), radius), g.tree, radius,
                   &pass);

  Rng rng(mix_seed(7, ascii_tag("chain")), 0);
  PhotonPath path;
  auto trace = [&](MadeWhenRead& numbers) {
    trace_photon_path(ctx, numbers, max_depth, &path);
    return visible_under_gather_radii(path, g.eye.hit_points, g.tree);
  };
  MadeWhenRead first(rng);
  do first.u.clear();
  while (!trace(first));
  std::vector<Real> state = first.u;
  MutationAdaptation adaptation;
  int past_prefix = 0, mutations = 0;
  for (int k = 0; k < steps; ++k) {
    MadeWhenRead y(rng);
    if (trace(y)) {
      state = y.u;
    } else {
      MadeWhenRead proposal(rng, &state, state.size(), adaptation.d());
      const bool visible = trace(proposal);
      rng.uniform_double();  // the acceptance test: RAPT's F is 0 or 1, so it decides nothing
      adaptation.record(visible);
      ++mutations;
      past_prefix += proposal.u.size() > state.size();
      if (visible) state = proposal.u;
    }
    MadeWhenRead replay(rng);
    replay.u = state;
    trace_photon_path(ctx, replay, max_depth, &path);
    ASSERT_EQ(replay.u.size(), state.size()) << "step " << k;  // the state's trace read only its own numbers
    record_photon_path(path, 1.0, g.eye.hit_points, g.tree, ctx.scene, &rebuilt);
  }
  EXPECT_EQ(shooter.counters().mutations, uint64_t(mutations));
  EXPECT_GE(past_prefix, 50);  // proposals that read fresh numbers past their state's prefix
  EXPECT_GT(expect_same_sums(pass, rebuilt), 0);
}

}  // namespace
}  // namespace ps
