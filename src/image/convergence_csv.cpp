#include "image/convergence_csv.h"

#include <cstdio>
#include <utility>

#include "image/metrics.h"

namespace ps {

ConvergenceCsv::ConvergenceCsv(std::string path, const Image& reference, LateFailures& late)
    : path_(std::move(path)), reference_(reference), late_(late) {}

void ConvergenceCsv::add_row(int64_t iteration, uint64_t photon_paths, double render_seconds, const Image& image) {
  if (failed_) return;
  const ImageMetrics m = compare_images(reference_, image);
  char row[256];
  std::snprintf(row, sizeof row, "%lld,%llu,%.6f,%.9g,%.9g\n", (long long)iteration, (unsigned long long)photon_paths,
                render_seconds, m.rmse, m.relmse);
  failed_ = !late_.attempt([&] {
    if (!file_) {
      file_ = std::make_unique<AtomicFile>(path_);
      file_->write("iteration,photon_paths,render_seconds,rmse,relmse\n");
    }
    file_->write(row);
    file_->flush();  // rows reach the temporary file as they are written
  });
  if (failed_) file_.reset();
}

void ConvergenceCsv::commit() {
  if (failed_ || !file_) return;
  failed_ = !late_.attempt([&] { file_->commit(); });
  file_.reset();
}

}  // namespace ps
