#!/usr/bin/env bash
# make bench: every benchmark, figures printed, nothing asserted.
#   1. ray tracing: Mrays per CPU second on 1M rays (half camera rays, half
#      cosine rays leaving random surface points), median of 5 runs, per
#      scene and on a Cornell split to 358 x 19^2 = 129,238 triangles (issue
#      13's 130,698-triangle Cornell); beside each, Embree 3 on the same rays
#      (bench_embree) when Debian's libembree-dev is installed, and the ratio;
#   2. SPPM at the paper's resolutions and photons per pass, per method:
#      ups (4 passes), rapt (4 passes), ours (10 UPS passes + 4 chain passes).
#      The paper's Table 1 (visible shares, UPS / RAPT / ours):
#      Door 1.5 / 36.4 / 43.7 %, Dark Room 23.6 / 61.9 / 71.2 %, Cornell 72.1 / 84.7 / 83.2 %;
#   3. at 160x120 (12.5K / 6.25K photons per pass): ours' chain step in UPS
#      paths (chain_step_ups_paths) and UPS's eye_s + kdtree_s per iteration;
#   4. UPS's per-iteration overhead outside the photon pass (eye pass, kd-tree,
#      statistics), Door 160x120, 12.5K photons, 40 iterations, median of 5 runs.
#   5. the path tracer (bench_pt): samples (camera paths) per CPU second at
#      128x72, 32 paths per pixel, median of 5 renders, per scene;
#   6. what the plain tier (--plain) costs: its render time over the default's,
#      per scene and method, median of 3 interleaved rounds.
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/../.."
echo "== ray tracing (bench_trace, median of 5 runs of 1M rays, per CPU second)"
embree=0
if cmake --build "$build" --target bench_embree >/dev/null 2>&1; then embree=1; fi
median() { sed -n 's/.*mrays_per_s_median=\([0-9.]*\).*/\1/p'; }
for args in "scenes/door.gltf" "scenes/darkroom.gltf" "scenes/cornell.gltf" "scenes/cornell.gltf --split 19"; do
  # shellcheck disable=SC2086 # args holds a scene and its options
  ours=$("$build/bench_trace" $args --rays 1000000 --runs 5)
  echo "$ours"
  if [ "$embree" = 1 ]; then
    # shellcheck disable=SC2086
    theirs=$("$build/bench_embree" $args --rays 1000000 --runs 5)
    echo "  embree: $theirs"
    echo "  ratio bvh/embree: $(awk -v a="$(echo "$ours" | median)" -v b="$(echo "$theirs" | median)" 'BEGIN { if (b > 0) printf "%.3f", a / b; else print "n/a" }')"
  fi
done
[ "$embree" = 1 ] || echo "  (no Embree comparison: Debian's libembree-dev is not installed)"
echo "== SPPM per method (bench_sppm)"
echo "   the paper's Table 1, visible shares UPS / RAPT / ours: Door 1.5 / 36.4 / 43.7 %,"
echo "   Dark Room 23.6 / 61.9 / 71.2 %, Cornell 72.1 / 84.7 / 83.2 % (notes/results.md: two definitions)"
for method in ups rapt ours; do
  "$build/bench_sppm" scenes/door.gltf 640 480 200000 4 "$method"
  "$build/bench_sppm" scenes/darkroom.gltf 640 480 100000 4 "$method"
  "$build/bench_sppm" scenes/cornell.gltf 512 512 50000 4 "$method"
done
echo "== a chain step in UPS paths, and UPS's per-iteration overhead (160x120; issue 13 parts 2 and 3)"
"$build/bench_sppm" scenes/door.gltf 160 120 12500 4 ours
"$build/bench_sppm" scenes/darkroom.gltf 160 120 6250 4 ours
echo "   the same over 20 chain passes (the first chain pass costs about 4 ms more: notes/speed.md, \"M(p) grid\")"
"$build/bench_sppm" scenes/door.gltf 160 120 12500 20 ours
"$build/bench_sppm" scenes/darkroom.gltf 160 120 6250 20 ours
"$build/bench_sppm" scenes/door.gltf 160 120 12500 10 ups
echo "== UPS per-iteration overhead outside the photon pass (Door 160x120, 12.5K photons, 40 iterations; issue 13 part 3)"
overheads=()
for run in 1 2 3 4 5; do
  line=$("$build/bench_sppm" scenes/door.gltf 160 120 12500 40 ups | grep '^overhead_per_iteration:')
  echo "  run $run: ${line#overhead_per_iteration: }"
  overheads+=("$(echo "$line" | sed 's/.*total_s=\([0-9.]*\).*/\1/')")
done
echo "  median total_s: $(printf '%s\n' "${overheads[@]}" | sort -g | sed -n 3p)"
echo "== the path tracer: samples per CPU second at 128x72 (bench_pt, median of 5; issue 13 part 4)"
for scene in door darkroom cornell; do
  "$build/bench_pt" "scenes/$scene.gltf" 128 72 32 5
done
echo "== the plain tier's cost: render_seconds with --plain over the default's (median of 3 interleaved rounds)"
echo "   (the same pixels bit for bit: notes/reading.md; pt 128x72 x 16 paths, SPPM 160x120, 8 iterations,"
echo "   ours 2 of them UPS)"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
render_seconds() { sed -n 's/.*"render_seconds": \([0-9.e+-]*\).*/\1/p' "$1"; }
for scene in door darkroom cornell; do
  for method in pt ups rapt ours; do
    case $method in
      pt) args=(--spp 16 --width 128 --height 72) ;;
      ours) args=(--iterations 8 --preprocess-passes 2 --width 160 --height 120 --photons 12500) ;;  # 6 chain passes
      *) args=(--iterations 8 --width 160 --height 120 --photons 12500) ;;
    esac
    ratios=()
    for round in 1 2 3; do
      for tier in fast plain; do
        flag=()
        [ "$tier" = plain ] && flag=(--plain)
        "$build/photonshoot" render "scenes/$scene.gltf" --method "$method" "${args[@]}" --seed "$round" --quiet \
          "${flag[@]}" --out "$work/$tier.exr" --stats "$work/$tier.json" > /dev/null
      done
      ratios+=("$(awk -v p="$(render_seconds "$work/plain.json")" -v f="$(render_seconds "$work/fast.json")" \
        'BEGIN { printf "%.3f", (f > 0 ? p / f : 0) }')")
    done
    echo "  $scene $method: plain/fast $(printf '%s\n' "${ratios[@]}" | sort -g | sed -n 2p) (rounds: ${ratios[*]})"
  done
done
