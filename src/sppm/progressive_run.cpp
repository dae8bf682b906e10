#include "sppm/progressive_run.h"

#include <cstdio>
#include <string>

#include "image/exr_io.h"
#include "sppm/sppm_dump.h"
#include "util/deadline.h"
#include "util/interrupt.h"
#include "util/timer.h"

namespace ps {

std::string iteration_dump_dir(const std::string& dir, int64_t i) {
  char name[32];
  std::snprintf(name, sizeof name, "/iter-%04lld", (long long)i);
  return dir + name;
}

int64_t dump_dir_iteration(const std::string& name) {
  const std::string prefix = "iter-";
  if (name.size() <= prefix.size() || name.size() > prefix.size() + 18 || name.rfind(prefix, 0) != 0 ||
      name.find_first_not_of("0123456789", prefix.size()) != std::string::npos)
    return 0;
  const int64_t i = std::stoll(name.substr(prefix.size()));
  return iteration_dump_dir("", i) == "/" + name ? i : 0;
}

std::string checkpoint_path(const std::string& prefix, int64_t i) {
  char name[32];
  std::snprintf(name, sizeof name, ".iter%04lld.exr", (long long)i);
  return prefix + name;
}

double run_progressive(SppmRenderer& renderer, const ProgressiveRunSettings& settings, LateFailures& late) {
  double render_seconds = 0;
  double last_drawn = -1;
  for (;;) {
    bool iterations_done = settings.iterations > 0 && renderer.iterations() >= settings.iterations;
    bool time_done = settings.seconds > 0 && render_seconds >= settings.seconds;
    bool interrupted = renderer.iterations() > 0 && interrupt_signal() != 0;
    if (iterations_done || time_done || interrupted) break;
    // The photon pass ends early once the budget left is spent (or on an interrupt).
    const Deadline deadline(settings.seconds > 0 ? settings.seconds - render_seconds : 0.0);
    Timer t;
    renderer.run_iteration(deadline);
    render_seconds += t.seconds();
    const int64_t i = renderer.iterations();
    if (!settings.quiet && i == 1) std::fprintf(stderr, "sppm: initial radius R_0 = %.6g m\n", renderer.initial_radius());
    if (!settings.quiet && render_seconds - last_drawn >= 0.5) {
      last_drawn = render_seconds;
      std::fprintf(stderr, "\rsppm: iteration %lld, %llu photon paths, %.1f s", (long long)i,
                   (unsigned long long)renderer.photon_paths(), render_seconds);
      std::fflush(stderr);
    }
    if (settings.convergence && is_checkpoint(i)) {
      const Image image = renderer.image();
      settings.convergence->add_row(i, renderer.photon_paths(), render_seconds, image);
      late.attempt([&] { write_exr(checkpoint_path(settings.checkpoint_prefix, i), image); });
    }
    if (settings.dump_every > 0 && i % settings.dump_every == 0)
      late.attempt([&] { dump_sppm_run(renderer, iteration_dump_dir(settings.dump_dir, i)); });
  }
  // The last iteration ends the curve even when it is no checkpoint (a
  // time budget rarely ends on a power of two).
  if (settings.convergence && renderer.iterations() > 0 && !is_checkpoint(renderer.iterations()))
    settings.convergence->add_row(renderer.iterations(), renderer.photon_paths(), render_seconds, renderer.image());
  if (settings.convergence) settings.convergence->commit();
  if (!settings.quiet)
    std::fprintf(stderr, "\rsppm: %lld iterations, %llu photon paths, %.2f s\n", (long long)renderer.iterations(),
                 (unsigned long long)renderer.photon_paths(), render_seconds);
  return render_seconds;
}

}  // namespace ps
