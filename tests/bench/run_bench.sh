#!/usr/bin/env bash
# make bench: every benchmark, figures printed, nothing asserted.
#   1. ray tracing: Mrays/s on 1M rays (half camera rays, half cosine rays
#      leaving random surface points), median of 5 runs, per scene and on a
#      Cornell subdivided to about 100K triangles (358 x 256 = 91,648);
#   2. SPPM at the paper's resolutions and photons per pass, per method:
#      ups (4 passes), rapt (4 passes), ours (10 UPS passes + 4 chain passes).
#      The paper's Table 1 (visible shares, UPS / RAPT / ours):
#      Door 1.5 / 36.4 / 43.7 %, Dark Room 23.6 / 61.9 / 71.2 %, Cornell 72.1 / 84.7 / 83.2 %.
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/../.."
echo "== ray tracing (bench_trace, median of 5 runs of 1M rays)"
for scene in door darkroom cornell; do
  "$build/bench_trace" "scenes/$scene.gltf" --rays 1000000 --runs 5
done
"$build/bench_trace" scenes/cornell.gltf --rays 1000000 --runs 5 --subdivide-to 90000
echo "== SPPM per method (bench_sppm)"
echo "   the paper's Table 1, visible shares UPS / RAPT / ours: Door 1.5 / 36.4 / 43.7 %,"
echo "   Dark Room 23.6 / 61.9 / 71.2 %, Cornell 72.1 / 84.7 / 83.2 % (notes/results.md: two definitions)"
for method in ups rapt ours; do
  "$build/bench_sppm" scenes/door.gltf 640 480 200000 4 "$method"
  "$build/bench_sppm" scenes/darkroom.gltf 640 480 100000 4 "$method"
  "$build/bench_sppm" scenes/cornell.gltf 512 512 50000 4 "$method"
done
