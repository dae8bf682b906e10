// The convergence record of --reference (notes/formats.md, "Convergence"):
// OUT.convergence.csv, header iteration,photon_paths,render_seconds,rmse,
// relmse and a row per checkpoint, for the SPPM runs and pt's rounds alike.
// The rows go into a temporary file as they come (util/atomic_file.h),
// opened at the first row (a run refused before its first iteration makes
// nothing) and renamed at the end of the run. A row or the rename that
// cannot be written fails late and alone (notes/formats.md, "Outputs"):
// the CSV is dropped (the previous one stays), its RunError goes to
// `late`, and the run goes on.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "image/image.h"
#include "util/atomic_file.h"
#include "util/late_failures.h"

namespace ps {

class ConvergenceCsv {
 public:
  // `reference` and `late` must outlive the record.
  ConvergenceCsv(std::string path, const Image& reference, LateFailures& late);

  // One row: the error of `image` against the reference, relMSE with
  // eps = 0.01 (image/metrics.h).
  void add_row(int64_t iteration, uint64_t photon_paths, double render_seconds, const Image& image);
  // Renames the rows onto the CSV.
  void commit();

 private:
  std::string path_;
  const Image& reference_;
  LateFailures& late_;
  std::unique_ptr<AtomicFile> file_;
  bool failed_ = false;
};

}  // namespace ps
