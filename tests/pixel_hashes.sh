#!/usr/bin/env bash
# Prints a hash of the pixel and dump data of a fixed set of runs, so that a
# change meant to move no pixel (a refactor, a speed-up on the same random
# streams) can be checked: run it before and after, and diff the outputs.
#   bash tests/pixel_hashes.sh [BUILD_DIR] > before.txt
# The set: every method on every scene at 32x24 with a fixed seed (the
# Metropolis methods in both exchanges, ours in both normalizations, with
# enough iterations that the frozen f of Eq. (11) freezes, RAPT with its
# running share and, in lines of their own, with its per-pass share), the
# PPM radius rule once, --paper once per chain method (the same pixels as
# the lines that spell out its choices), trace-rays' hits, and one --dump of ours (hit points,
# statistics and every map). Headers are not hashed (render_seconds differs
# run to run; tests/tools/pixel_hash.cpp). Every variant option is spelled
# out, so a change of default does not change what a line means.
set -euo pipefail
build=${1:-build}
cd "$(dirname "$0")/.."
bin="$build/photonshoot"
hash="$build/pixel_hash"
for tool in "$bin" "$hash"; do
  [ -x "$tool" ] || { echo "pixel_hashes.sh: $tool not built (make build)" >&2; exit 2; }
done
hash=$(cd "$(dirname "$hash")" && pwd)/$(basename "$hash")  # absolute: the dump's hashes run from $work
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

size=(--width 32 --height 24)
seeded=(--seed 7 --quiet)  # every method but eyelight, which reads neither
sppm=(--iterations 14 --photons 1500)
chain=(--initial-state 1)
ours=(--preprocess-passes 2 --delta 0.3 --k 4 --rho-mid mean --median-window 3 --visibility-radius 0)

run() {  # run NAME SCENE ARGS...: renders into $work/NAME.exr
  local name=$1 scene=$2
  shift 2
  "$bin" render "scenes/$scene.gltf" "${size[@]}" "$@" --out "$work/$name.exr" > /dev/null
  "$hash" "$work/$name.exr" | sed "s|$work/||"
}

for scene in door darkroom cornell; do
  run "${scene}_pt" "$scene" --method pt "${seeded[@]}" --spp 4
  run "${scene}_eyelight" "$scene" --method eyelight
  run "${scene}_ups" "$scene" --method ups "${seeded[@]}" "${sppm[@]}"
  for exchange in paper mh; do
    run "${scene}_rapt_$exchange" "$scene" --method rapt "${seeded[@]}" "${sppm[@]}" "${chain[@]}" --exchange "$exchange" \
      --rapt-share running
    for normalization in frozen running; do
      run "${scene}_ours_${exchange}_$normalization" "$scene" --method ours "${seeded[@]}" "${sppm[@]}" "${chain[@]}" \
        "${ours[@]}" --exchange "$exchange" --normalization "$normalization"
    done
  done
done
run cornell_ups_ppm cornell --method ups "${seeded[@]}" "${sppm[@]}" --radius-rule ppm
for scene in door darkroom cornell; do
  for exchange in paper mh; do
    run "${scene}_rapt_pass_$exchange" "$scene" --method rapt "${seeded[@]}" "${sppm[@]}" "${chain[@]}" \
      --exchange "$exchange" --rapt-share pass
  done
done
run cornell_rapt_paper_flag cornell --method rapt "${seeded[@]}" "${sppm[@]}" "${chain[@]}" --paper
run cornell_ours_paper_flag cornell --method ours "${seeded[@]}" "${sppm[@]}" "${chain[@]}" "${ours[@]}" --paper

# trace-rays: 2000 rays from inside the Cornell box, fixed by a linear
# congruential sequence (perl, part of every Debian system).
perl -e '
  my $s = 12345; sub u { $s = (1103515245 * $s + 12345) % 2147483648; return $s / 2147483648; }
  for (1 .. 2000) {
    my ($x, $y, $z) = (2 * u() - 1, 2 * u() - 1, 2 * u() - 1);
    my $n = sqrt($x * $x + $y * $y + $z * $z) || 1;
    print pack("f<8", 0.1 * u(), 0.5 + 0.5 * u(), 0.1 * u(), $x / $n, $y / $n, $z / $n, 0, 1e30);
  }' > "$work/cornell.rays"
"$bin" trace-rays scenes/cornell.gltf "$work/cornell.rays" "$work/cornell.hits" > /dev/null
"$hash" "$work/cornell.hits" | sed "s|$work/||"

# One dump: ours on the Door (hit points, R, N, tau, photon distribution, maps).
"$bin" render scenes/door.gltf "${size[@]}" --method ours "${seeded[@]}" "${sppm[@]}" "${chain[@]}" "${ours[@]}" \
  --exchange mh --normalization running --dump "$work/dump" --out "$work/door_dump.exr" > /dev/null
(cd "$work" && find dump -type f | LC_ALL=C sort | while read -r f; do "$hash" "$f"; done)
