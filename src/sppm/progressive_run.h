// Driving an SPPM renderer over iterations: the stopping rule (iterations
// and/or a time budget), the progress line, and the convergence record
// against a reference (a CSV row and an image at iterations 1, 2, 4, 8, ...,
// and a last CSV row at the final iteration).
#pragma once

#include <string>

#include "image/convergence_csv.h"
#include "sppm/sppm_renderer.h"
#include "util/late_failures.h"
#include "util/option_table.h"

namespace ps {

// Defaults of the command line's options: the option table's (util/option_table.h).
struct ProgressiveRunSettings {
  // Stop after this many (0: no limit; then seconds must be > 0).
  int64_t iterations = option_default<int64_t>(option::iterations);
  // Stop once this much render time has passed (0: no limit).
  double seconds = option_default<double>(option::seconds);
  // With it: the CSV's rows (image/convergence_csv.h) and the checkpoint
  // images <checkpoint_prefix>.iter0004.exr ("<dir>/<stem>" of --out).
  ConvergenceCsv* convergence = nullptr;
  std::string checkpoint_prefix;
  // --dump-every K with --dump DIR: after every K-th iteration the run's
  // dumps into DIR/iter-NNNN (sppm/sppm_dump.h); 0: none during the run.
  int64_t dump_every = option_default<int64_t>(option::dump_every);
  std::string dump_dir;
  bool quiet = false;
};

// Runs until a limit is reached or, after at least one iteration, an
// interrupt was caught (util/interrupt.h); returns the render seconds (time
// spent in iterations, not in checkpoints or dumps). A time budget is also
// passed down to the photon passes, which end early when it is spent.
// The CSV, the checkpoint images and the dumps are written whole or not at
// all (util/atomic_file.h); one that cannot be written goes into `late` and
// the run goes on to its end (notes/formats.md, "Outputs").
double run_progressive(SppmRenderer& renderer, const ProgressiveRunSettings& settings, LateFailures& late);

// The name of iteration i's checkpoint image: <prefix>.iter0004.exr (at
// least four digits).
std::string checkpoint_path(const std::string& prefix, int64_t i);

// Checkpoint iterations: 1, 2, 4, 8, ...
inline bool is_checkpoint(int64_t i) { return i > 0 && (i & (i - 1)) == 0; }

// The directory of iteration i's dump under DIR: DIR/iter-0001, ...
// (at least four digits).
std::string iteration_dump_dir(const std::string& dir, int64_t i);

// The iteration whose dump directory is named `name` ("iter-0012": 12), as
// iteration_dump_dir spells it; 0 for any other name.
int64_t dump_dir_iteration(const std::string& name);

}  // namespace ps
