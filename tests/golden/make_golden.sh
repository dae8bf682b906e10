#!/usr/bin/env bash
# Runs the golden runs of tests/golden/golden.conf and prints one hash line
# per stage output, "<hash>  NAME/FILE" (notes/formats.md, "Golden runs"):
#   NAME/image.exr                 the rendered image (R, G, B and, for pt, sigma)
#   NAME/iter-000I/<file>          SPPM: the dump after iteration I: hit_points.csv,
#                                  radius.exr, photon_count.exr, flux.exr,
#                                  flux_chain.exr (rapt, ours), photon_distribution.exr,
#                                  and for ours the maps once built
# in the order of the configuration, each run's files in byte order of their
# names. EXRs are hashed by tests/tools/pixel_hash --with-sigma (pixels, not
# headers), CSVs by their bytes; PNG previews are not stage outputs.
#   bash tests/golden/make_golden.sh BUILD_DIR [OUT_DIR] > golden.txt
# With OUT_DIR the runs' files stay there (OUT_DIR/NAME/...), else in a
# temporary directory removed at the end. make golden rewrites
# tests/golden/golden.expected with this output; the ctests GoldenRuns and
# GoldenRunsPlain (tests/golden/check_golden.sh) compare with it.
# With GOLDEN_TIER=plain every run also takes --plain (the plain tier,
# notes/reading.md), whose stage outputs must be the same, bit for bit.
set -euo pipefail
build=${1:?usage: make_golden.sh BUILD_DIR [OUT_DIR]}
cd "$(dirname "$0")/../.."
bin="$build/photonshoot"
hash="$build/pixel_hash"
for tool in "$bin" "$hash"; do
  [ -x "$tool" ] || { echo "make_golden.sh: $tool not built (make build)" >&2; exit 2; }
done
if [ -n "${2:-}" ]; then
  work=$2
  rm -rf "$work"
  mkdir -p "$work"
else
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
fi
work=$(cd "$work" && pwd)
hash=$(cd "$(dirname "$hash")" && pwd)/$(basename "$hash")

while read -r name scene args; do
  case "$name" in '' | '#'*) continue ;; esac
  # shellcheck disable=SC2206  # the arguments are space-separated words
  argv=($args)
  dump=()
  [ "${GOLDEN_TIER:-fast}" = plain ] && argv+=(--plain)
  case " $args " in *" --method ups "* | *" --method rapt "* | *" --method ours "*)
    dump=(--dump "$work/$name/dump" --dump-every 1) ;;
  esac
  mkdir -p "$work/$name"
  if ! "$bin" render "scenes/$scene.gltf" "${argv[@]}" "${dump[@]}" --out "$work/$name/image.exr" \
      > "$work/$name/log.txt" 2>&1; then
    echo "make_golden.sh: run $name failed:" >&2
    cat "$work/$name/log.txt" >&2
    exit 1
  fi
  (
    cd "$work/$name"
    files=(image.exr)
    if [ -d dump ]; then
      while IFS= read -r f; do files+=("dump/$f"); done < <(cd dump && find iter-* -type f \( -name '*.exr' -o -name '*.csv' \) | LC_ALL=C sort)
    fi
    "$hash" --with-sigma "${files[@]}" | sed "s|  dump/|  |; s|  |  $name/|"
  )
done < tests/golden/golden.conf
