#include "sppm/progressive_run.h"

#include <cstdio>
#include <memory>

#include "image/exr_io.h"
#include "image/metrics.h"
#include "sppm/sppm_dump.h"
#include "util/atomic_file.h"
#include "util/deadline.h"
#include "util/interrupt.h"
#include "util/timer.h"

namespace ps {

namespace {

void write_convergence_row(AtomicFile& csv, const SppmRenderer& renderer, const Image& reference, const Image& image,
                           double render_seconds) {
  ImageMetrics m = compare_images(reference, image);
  char row[256];
  std::snprintf(row, sizeof row, "%lld,%llu,%.6f,%.9g,%.9g\n", (long long)renderer.iterations(),
                (unsigned long long)renderer.photon_paths(), render_seconds, m.rmse, m.relmse);
  csv.write(row);
  csv.flush();  // rows reach the temporary file as they are written
}

}  // namespace

std::string iteration_dump_dir(const std::string& dir, int64_t i) {
  char name[32];
  std::snprintf(name, sizeof name, "/iter-%04lld", (long long)i);
  return dir + name;
}

double run_progressive(SppmRenderer& renderer, const ProgressiveRunSettings& settings) {
  // Written to a temporary file beside the target, renamed at the end of
  // the run (interrupted too); a failed run leaves the previous CSV.
  std::unique_ptr<AtomicFile> csv;
  if (settings.reference) {
    csv = std::make_unique<AtomicFile>(settings.checkpoint_prefix + ".convergence.csv");
    csv->write("iteration,photon_paths,render_seconds,rmse,relmse\n");
    csv->flush();
  }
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
    if (settings.reference && is_checkpoint(i)) {
      Image image = renderer.image();
      write_convergence_row(*csv, renderer, *settings.reference, image, render_seconds);
      char name[32];
      std::snprintf(name, sizeof name, ".iter%04lld.exr", (long long)i);
      write_exr(settings.checkpoint_prefix + name, image);
    }
    if (settings.dump_every > 0 && i % settings.dump_every == 0)
      dump_sppm_run(renderer, iteration_dump_dir(settings.dump_dir, i));
  }
  // The last iteration ends the curve even when it is no checkpoint (a
  // time budget rarely ends on a power of two).
  if (settings.reference && renderer.iterations() > 0 && !is_checkpoint(renderer.iterations()))
    write_convergence_row(*csv, renderer, *settings.reference, renderer.image(), render_seconds);
  if (csv) csv->commit();
  if (!settings.quiet)
    std::fprintf(stderr, "\rsppm: %lld iterations, %llu photon paths, %.2f s\n", (long long)renderer.iterations(),
                 (unsigned long long)renderer.photon_paths(), render_seconds);
  return render_seconds;
}

}  // namespace ps
