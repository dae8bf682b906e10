// The path tracer at a time budget (`render --method pt --seconds T`):
// rounds of settings.spp paths per pixel, each one render_path_traced with
// its own seed, averaged, until T seconds of rendering have passed (at least
// one round; a round is never cut). Round 0 has the run's seed and a run of
// one round is that render bit for bit, so without a budget the image is
// today's. With a reference, the convergence record of the SPPM runs
// (sppm/progressive_run.h): a CSV row at rounds 1, 2, 4, ... and at the last.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "image/convergence_csv.h"
#include "image/image.h"
#include "render/pt/path_tracer.h"

namespace ps {

struct PathTracingRounds {
  double seconds = 0;                     // 0: one round
  ConvergenceCsv* convergence = nullptr;  // with it: the convergence CSV (image/convergence_csv.h)
};

// The seed of round r: the run's for round 0, then mixed (math/rng.h).
uint64_t round_seed(uint64_t seed, int64_t round);

// The rounds' running mean and sum of squared deviations per value
// (Welford), so that with R >= 2 rounds, the rounds being equal batches of
// spp paths, sigma^2 = M2 / ((R - 1) R) (notes/formats.md, "Standard error of
// path-traced pixels", B = R).
struct RoundMean {
  int64_t rounds = 0;
  std::vector<double> mean, m2;
};
void add_round(RoundMean& sum, const Image& round);
// The mean image; with R >= 2 its sigma and "sigma_batches" = R. Needs R >= 2
// (one round is its own image).
Image round_mean_image(const RoundMean& sum, int width, int height);

// The image of the rounds; *rounds and *render_seconds (time in rounds,
// not in the checkpoints' errors) as run.
Image render_path_traced_rounds(const RenderContext& ctx, const PathTracerSettings& settings,
                                const PathTracingRounds& run, PathTracerStats* stats, int64_t* rounds,
                                double* render_seconds);

}  // namespace ps
