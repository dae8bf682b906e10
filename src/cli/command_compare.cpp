// photonshoot compare A.exr B.exr: B's error against A as the reference,
// one "name: value" line per metric.
#include <cstdio>

#include "cli/commands.h"
#include "cli/output_paths.h"
#include "image/exr_io.h"
#include "image/metrics.h"
#include "image/png_preview.h"

namespace ps {

int run_compare(const Args& args) {
  if (args.has(option::diff))
    check_outputs({{"the reference", args.positional[0]}, {"the test image", args.positional[1]}},
                  {{"--diff", args.text(option::diff)}, {"the PNG preview of --diff", preview_path_for(args.text(option::diff))}});
  Image reference = read_exr(args.positional[0]);
  Image test = read_exr(args.positional[1]);
  ImageMetrics m = compare_images(reference, test);
  std::fputs(format_metrics(m).c_str(), stdout);
  if (args.has(option::diff)) {
    Image diff = difference_image(reference, test);
    write_exr(args.text(option::diff), diff);
    write_png_preview(preview_path_for(args.text(option::diff)), diff, 0.0);
  }
  return 0;
}

}  // namespace ps
