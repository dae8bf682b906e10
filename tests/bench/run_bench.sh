#!/usr/bin/env bash
# make bench: every benchmark, figures printed, nothing asserted.
#   1. ray tracing: Mrays/s on 1M rays (half camera rays, half cosine rays
#      leaving random surface points), median of 5 runs, per scene and on a
#      Cornell subdivided to about 100K triangles;
#   2. SPPM with uniform photon shooting at the paper's settings.
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/../.."
echo "== ray tracing (bench_trace, median of 5 runs of 1M rays)"
for scene in door darkroom cornell; do
  "$build/bench_trace" "scenes/$scene.gltf" --rays 1000000 --runs 5
done
"$build/bench_trace" scenes/cornell.gltf --rays 1000000 --runs 5 --subdivide-to 100000
echo "== SPPM, uniform photon shooting (bench_sppm, paper's resolutions and photons per pass)"
"$build/bench_sppm" scenes/door.gltf 640 480 200000 4
"$build/bench_sppm" scenes/darkroom.gltf 640 480 100000 4
"$build/bench_sppm" scenes/cornell.gltf 512 512 50000 4
