#include "render/pt/path_tracing_rounds.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "math/rng.h"
#include "util/timer.h"

namespace ps {

namespace {

// The checkpoints of sppm/progressive_run.h: 1, 2, 4, 8, ...
bool is_round_checkpoint(int64_t r) { return r > 0 && (r & (r - 1)) == 0; }

}  // namespace

uint64_t round_seed(uint64_t seed, int64_t round) { return round == 0 ? seed : mix_seed(seed, uint64_t(round)); }

void add_round(RoundMean& sum, const Image& round) {
  if (sum.rounds == 0) {
    sum.mean.assign(round.rgb.size(), 0.0);
    sum.m2.assign(round.rgb.size(), 0.0);
  }
  if (round.rgb.size() != sum.mean.size()) throw std::invalid_argument("add_round: rounds of different sizes");
  ++sum.rounds;
  const double n = double(sum.rounds);
  for (size_t i = 0; i < sum.mean.size(); ++i) {
    const double delta = double(round.rgb[i]) - sum.mean[i];
    sum.mean[i] += delta / n;
    sum.m2[i] += delta * (double(round.rgb[i]) - sum.mean[i]);
  }
}

Image round_mean_image(const RoundMean& sum, int width, int height) {
  if (sum.rounds < 2) throw std::invalid_argument("round_mean_image: needs 2 rounds or more");
  Image image(width, height);
  if (image.rgb.size() != sum.mean.size()) throw std::invalid_argument("round_mean_image: size mismatch");
  image.sigma.assign(image.rgb.size(), 0.0f);
  const double r = double(sum.rounds);
  for (size_t i = 0; i < sum.mean.size(); ++i) {
    image.rgb[i] = float(sum.mean[i]);
    image.sigma[i] = float(std::sqrt(std::max(0.0, sum.m2[i]) / ((r - 1) * r)));
  }
  image.metadata.emplace_back("sigma_batches", std::to_string(sum.rounds));
  return image;
}

Image render_path_traced_rounds(const RenderContext& ctx, const PathTracerSettings& settings,
                                const PathTracingRounds& run, PathTracerStats* stats, int64_t* rounds,
                                double* render_seconds) {
  PathTracerSettings round = settings;
  round.quiet = settings.quiet || run.seconds > 0;  // one progress line per round would flood stderr
  RoundMean sum;
  Image first;
  double seconds = 0;
  auto current = [&]() { return sum.rounds == 1 ? first : round_mean_image(sum, ctx.width, ctx.height); };
  do {
    round.seed = round_seed(settings.seed, sum.rounds);
    Timer t;
    Image image = render_path_traced(ctx, round, stats);
    if (sum.rounds == 0) first = image;
    add_round(sum, image);
    seconds += t.seconds();
    if (run.convergence && is_round_checkpoint(sum.rounds)) run.convergence->add_row(sum.rounds, 0, seconds, current());
  } while (run.seconds > 0 && seconds < run.seconds);
  Image image = current();
  if (run.convergence) {
    if (!is_round_checkpoint(sum.rounds)) run.convergence->add_row(sum.rounds, 0, seconds, image);
    run.convergence->commit();
  }
  if (!settings.quiet && run.seconds > 0)
    std::fprintf(stderr, "pt: %lld rounds of %d paths per pixel, %.2f s\n", (long long)sum.rounds, settings.spp,
                 seconds);
  *rounds = sum.rounds;
  *render_seconds = seconds;
  return image;
}

}  // namespace ps
