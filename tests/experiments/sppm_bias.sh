#!/usr/bin/env bash
# SPPM's own bias against iterations (issue 12, notes/sppm_bias.md): UPS
# against a path-traced reference on the three scenes and on two hard
# cases, the Door's occlusion edges at 128x72 and a thin gap (a two-sided
# lamp 2 cm below a ceiling, tests/experiments/thin_gap_scene.cpp). For each
# case: a reference (and a second one, another seed, to show the
# reference's own noise), SEEDS UPS runs whose checkpoints (iterations 1, 2, 4,
# ...) are written by --reference, and per checkpoint the bias of the seeds'
# mean over the image and over its worst 8x8 block (tests/tools/region_bias.cpp),
# beside R_i^2 / R_1^2 of Eq. (13).
#
#   tests/experiments/sppm_bias.sh [OUT_DIR]     (default notes/results/sppm_bias)
#
# Environment: ITERATIONS (per UPS run, default 512), SEEDS (default 3),
# SPP_SCALE and PHOTON_SCALE (factors on every reference's spp and every
# case's photons per pass, default 1), JOBS (cases run at once, default 1),
# REPORT_ONLY (1: only write results.md again from the images in OUT_DIR),
# PHOTONSHOOT, THIN_GAP_SCENE, REGION_BIAS (binaries).
# About 18 min of one core with the defaults (estimated from short runs),
# most of it the references.
# Never part of make test.
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${PHOTONSHOOT:-build/photonshoot}
GAP=${THIN_GAP_SCENE:-build/thin_gap_scene}
BIAS=${REGION_BIAS:-build/region_bias}
OUT=${1:-notes/results/sppm_bias}
ITERATIONS=${ITERATIONS:-512}
SEEDS=${SEEDS:-3}
SPP_SCALE=${SPP_SCALE:-1}
PHOTON_SCALE=${PHOTON_SCALE:-1}
JOBS=${JOBS:-1}
REPORT_ONLY=${REPORT_ONLY:-0}
BLOCK=8
ALPHA=0.7
for b in "$BIN" "$GAP" "$BIAS"; do
  [ -x "$b" ] || { echo "sppm_bias.sh: $b not found; build first (make build)" >&2; exit 1; }
done
mkdir -p "$OUT"
[ "$REPORT_ONLY" = 1 ] || "$GAP" "$OUT/thin_gap.gltf"

# name, scene, width, height, photons per pass, reference spp
cases=(
  "cornell scenes/cornell.gltf 64 64 10000 4096"
  "darkroom scenes/darkroom.gltf 80 60 10000 8192"
  "door scenes/door.gltf 128 72 10000 8192"
  "thin_gap $OUT/thin_gap.gltf 48 48 10000 8192"
)

# One case: its reference, then its UPS runs (they compare against it).
run_case() {
  local name=$1 scene=$2 w=$3 h=$4 t0 t1 t2 s
  local photons spp
  photons=$(awk -v n="$5" -v f="$PHOTON_SCALE" 'BEGIN { v = int(n * f); print v < 1 ? 1 : v }')
  spp=$(awk -v n="$6" -v f="$SPP_SCALE" 'BEGIN { v = int(n * f); print v < 1 ? 1 : v }')
  local common=(--width "$w" --height "$h" --quiet)
  t0=$(date +%s)
  "$BIN" render "$scene" --method pt --spp "$spp" --seed 7 "${common[@]}" --out "$OUT/${name}_pt.exr" > /dev/null
  t1=$(date +%s)
  for s in $(seq 1 "$SEEDS"); do
    "$BIN" render "$scene" --method ups --photons "$photons" --iterations "$ITERATIONS" --seed "$s" "${common[@]}" \
      --reference "$OUT/${name}_pt.exr" --stats "$OUT/${name}_ups_s$s.json" --out "$OUT/${name}_ups_s$s.exr" > /dev/null
  done
  t2=$(date +%s)
  # A second reference, another seed: its distance from the first bounds
  # what the reference's own noise adds to the bias figures.
  "$BIN" render "$scene" --method pt --spp "$spp" --seed 8 "${common[@]}" --out "$OUT/${name}_pt2.exr" > /dev/null
  echo "$name $w $h $photons $spp $((t1 - t0)) $((t2 - t1))" > "$OUT/${name}.settings"
  echo "sppm_bias.sh: $name done (reference $((t1 - t0)) s, UPS $((t2 - t1)) s, wall clock)" >&2
}

running=0
[ "$REPORT_ONLY" = 1 ] && cases_to_run=() || cases_to_run=("${cases[@]}")
for c in "${cases_to_run[@]}"; do
  if [ "$running" -ge "$JOBS" ]; then wait -n; running=$((running - 1)); fi
  # shellcheck disable=SC2086
  run_case $c &
  running=$((running + 1))
done
while [ "$running" -gt 0 ]; do wait -n; running=$((running - 1)); done

# R_i^2 / R_1^2 of Eq. (13): prod_{j=1}^{i-1} (j + alpha) / (j + 1).
area_ratio() { awk -v n="$1" -v a="$ALPHA" 'BEGIN { r = 1; for (j = 1; j < n; ++j) r *= (j + a) / (j + 1); printf "%.4f", r }'; }

{
  echo "# SPPM's own bias against iterations (tests/experiments/sppm_bias.sh)"
  echo
  echo "UPS (kz radii, alpha $ALPHA, R_0 four pixel footprints) against the path tracer; $SEEDS seeds;"
  echo "bias of the seeds' mean image in Rec. 709 luminance: over the image, and over the worst"
  echo "${BLOCK}x$BLOCK block (among blocks whose reference mean is at least 5 % of the image's);"
  echo "+- one standard error from the seeds' spread. Reference noise: the same figures for a second"
  echo "reference (seed 8) against the first. Settings: ITERATIONS=$ITERATIONS SEEDS=$SEEDS"
  echo "SPP_SCALE=$SPP_SCALE PHOTON_SCALE=$PHOTON_SCALE JOBS=$JOBS (run times are wall clock)."
  for c in "${cases[@]}"; do
    read -r name _ <<< "$c"
    read -r _ w h photons spp t_ref t_ups < "$OUT/${name}.settings"
    echo
    echo "## $name ($w x $h, $photons photons per pass; reference $spp spp, $t_ref s; UPS $t_ups s)"
    echo
    read -r _ nb _ _ _ nw _ _ _ nx _ ny < <("$BIAS" "$BLOCK" "$OUT/${name}_pt.exr" "$OUT/${name}_pt2.exr")
    awk -v nb="$nb" -v nw="$nw" -v x="$nx" -v y="$ny" \
      'BEGIN { printf "Reference noise: image %+.1f %%, worst block %+.1f %% at (%d, %d).\n", 100 * nb, 100 * nw, x, y }'
    echo
    echo "| iteration | R_i^2 / R_1^2 | image bias | worst block bias | at (x, y) |"
    echo "|---|---|---|---|---|"
    i=1
    while [ "$i" -le "$ITERATIONS" ]; do
      files=()
      for s in $(seq 1 "$SEEDS"); do
        f=$(printf "%s/%s_ups_s%d.iter%04d.exr" "$OUT" "$name" "$s" "$i")
        [ -f "$f" ] || f=$OUT/${name}_ups_s$s.exr
        files+=("$f")
      done
      read -r _ mb _ mse _ wb _ wse _ wx _ wy < <("$BIAS" "$BLOCK" "$OUT/${name}_pt.exr" "${files[@]}")
      awk -v i="$i" -v r="$(area_ratio "$i")" -v mb="$mb" -v mse="$mse" -v wb="$wb" -v wse="$wse" -v x="$wx" -v y="$wy" \
        'BEGIN { printf "| %d | %s | %+.1f %% +- %.1f | %+.1f %% +- %.1f | (%d, %d) |\n", i, r, 100 * mb, 100 * mse, 100 * wb, 100 * wse, x, y }'
      i=$((i * 2))
    done
  done
} > "$OUT/results.md"
cat "$OUT/results.md"
