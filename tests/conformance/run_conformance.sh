#!/usr/bin/env bash
# Runs the conformance set (notes/formats.md, "Conformance set") into
# OUT_DIR and writes OUT_DIR/hashes.txt, one line per output, "<hash>  FILE":
#   bash tests/conformance/run_conformance.sh BUILD_DIR OUT_DIR
# First the generator (generate_conformance) writes the scenes and
# roulette_edge.u (the roulette numbers at q) into OUT_DIR/generated, and the committed
# tests/data/conformance/*.gltf must be its output, byte for byte. Then for
# every scene of tests/conformance/conformance.conf, into OUT_DIR/NAME/:
#   trace-photons --write-u PATHS: pass1.u (the vectors of UPS pass 1 of
#     seed 1) and pass1.photons, with --stats trace.json;
#   render --method ups --photons PATHS, one iteration of the same pass: dump/ (hit_points.csv,
#     radius.exr, photon_count.exr, flux.exr, photon_distribution.exr),
#     image.exr, render.json;
# and for `roulette` also edge.photons and edge.json, the trace of
# roulette_edge.u. Hashed with tests/tools/pixel_hash (EXRs by their pixels,
# every other file by its bytes; notes/formats.md, "Golden runs"). The
# ctests ConformanceRuns (this script), ConformanceHashes (against
# tests/data/conformance/conformance.expected) and test_conformance (the
# coverage of every branch, from the stats and dumps) read OUT_DIR.
set -euo pipefail
build=${1:?usage: run_conformance.sh BUILD_DIR OUT_DIR}
out=${2:?usage: run_conformance.sh BUILD_DIR OUT_DIR}
build=$(cd "$build" && pwd)
cd "$(dirname "$0")/../.."
data=tests/data/conformance
bin="$build/photonshoot"
hash="$build/pixel_hash"
gen="$build/generate_conformance"
for tool in "$bin" "$hash" "$gen"; do
  [ -x "$tool" ] || { echo "run_conformance.sh: $tool not built (make build)" >&2; exit 2; }
done
rm -rf "$out"
mkdir -p "$out/generated"
out=$(cd "$out" && pwd)

"$gen" "$out/generated" > "$out/generated/log.txt"
"$gen" --roulette-edge "$out/generated/roulette_edge.u" >> "$out/generated/log.txt"
for f in "$out"/generated/*.gltf "$data"/*.gltf; do
  name=$(basename "$f")
  if ! cmp -s "$out/generated/$name" "$data/$name"; then
    echo "run_conformance.sh: $data/$name is not what generate_conformance writes (make conformance rewrites the set)" >&2
    exit 1
  fi
done

# The settings of every run; each option that changes a number is spelled out.
common=(--seed 1 --max-depth 16)
render=(--method ups --iterations 1 --width 32 --height 32 --camera 0 --alpha 0.7
        --radius 0 --radius-rule kz --visibility-radius 0 --quiet)
files=(generated/roulette_edge.u)
while read -r name paths _; do
  case "$name" in '' | '#'*) continue ;; esac
  scene="$data/$name.gltf"
  mkdir -p "$out/$name"
  if ! "$bin" trace-photons "$scene" "$out/$name/pass1.u" "$out/$name/pass1.photons" --write-u "$paths" --pass 1 \
      "${common[@]}" --stats "$out/$name/trace.json" > "$out/$name/trace.txt" 2>&1 ||
     ! "$bin" render "$scene" "${render[@]}" --photons "$paths" "${common[@]}" --dump "$out/$name/dump" --stats "$out/$name/render.json" \
      --out "$out/$name/image.exr" > "$out/$name/render.txt" 2>&1; then
    echo "run_conformance.sh: a run of $name failed:" >&2
    cat "$out/$name"/*.txt >&2
    exit 1
  fi
  files+=("$name/pass1.u" "$name/pass1.photons" "$name/image.exr")
  while IFS= read -r f; do files+=("$name/dump/$f"); done < <(cd "$out/$name/dump" && find . -maxdepth 1 -type f \( -name '*.exr' -o -name '*.csv' \) | sed 's|^\./||' | LC_ALL=C sort)
  if [ "$name" = roulette ]; then
    "$bin" trace-photons "$scene" "$out/generated/roulette_edge.u" "$out/$name/edge.photons" --max-depth 16 \
      --stats "$out/$name/edge.json" > "$out/$name/edge.txt"
    files+=("$name/edge.photons")
  fi
done < tests/conformance/conformance.conf
(cd "$out" && "$hash" "${files[@]}") > "$out/hashes.txt"
echo "run_conformance.sh: $(wc -l < "$out/hashes.txt") outputs hashed into $out/hashes.txt"
