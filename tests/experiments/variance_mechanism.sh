#!/usr/bin/env bash
# make experiments-mechanism: the mechanism at equal iterations and equal
# photon paths (issue 27, part 1). With the radii of Eq. (13) every method
# has the same radii at the same iteration, so ups, rapt and ours (the
# defaults) share SPPM's radius bias there and their differences are noise.
# On the Door and the Dark Room, several seeds of each method at a fixed
# number of iterations (not a time budget: machine load does not matter);
# the checkpoints of --reference give the images at 16, 64, 256, ... Then,
# per checkpoint, the per-pixel variance over seeds (Rec. 709 luminance)
# over the whole image and over pixels binned by ours' maps (Eq. (8) V,
# Eq. (9) S, Eq. (10) m, from one fixed seed's --dump), the mean over
# seeds against the reference (bias), the photons per pixel, and the
# variance's law in the iterations (tests/tools/variance_bins.cpp).
#
#   tests/experiments/variance_mechanism.sh [quick|scaled]     (default scaled)
#
# scaled: 160x120, Door 12.5K photons per pass, Dark Room 6.25K, R_0 and
# r_vis the defaults (four pixel footprints), 1024 iterations, seeds 1-16,
# references scenes/reference-scaled/. Machine time: 67 s of CPU per seed
# on the Door and 35 s on the Dark Room (the three methods; measured with
# the binary of issue 27), 16 seeds 27 min. quick: 80x60, 64
# iterations, seeds 1-4, the quick references (a check of the pipeline).
# Resumes: a finished run is kept (runs_lib.sh); the runs go seed by seed,
# so a stopped run leaves whole seeds. REPORT_ONLY=1 makes the tables from
# the runs there.
#
# Environment: SEEDS, SCENES (door darkroom), METHODS (ups rapt ours-mh),
# ITERATIONS, CHECKPOINTS (the iterations reported, powers of 2 up to
# ITERATIONS), MAP_SEED (whose maps bin the pixels, default the first
# seed), JOBS (runs at once, default 1), RESULTS_DIR (default
# notes/results/scaled-v3/mechanism, quick: notes/results/quick/mechanism),
# REF_DIR, PHOTONSHOOT, VARIANCE_BINS (binaries), PHOTONSHOOT_SOURCE (what
# the binary was built from, for binary.txt: one binary per folder,
# runs_lib.sh's check_binary), REPORT_ONLY, DRY_RUN (print the plan and its
# time only).
#
# Output under RESULTS_DIR: runs/<scene>_i<iterations>_<method>_s<seed>/
# (as run_experiments.sh's, with the checkpoints' EXRs, dump/ and
# cpu_seconds.txt), binary.txt, bins.csv (every bin of every map, method and
# checkpoint), law.csv, cost.csv, mechanism.md (the tables), plots/ and
# run_info.md.
set -euo pipefail
cd "$(dirname "$0")/../.."
here=tests/experiments
# shellcheck source=tests/experiments/runs_lib.sh
. "$here/runs_lib.sh"

variant=${1:-scaled}
case "$variant" in
  quick) def_seeds="1 2 3 4" def_iterations=64 def_out=notes/results/quick/mechanism ;;
  scaled) def_seeds=$(seq -s ' ' 1 16) def_iterations=1024 def_out=notes/results/scaled-v3/mechanism ;;
  *) echo "usage: $0 [quick|scaled]" >&2; exit 2 ;;
esac
BIN=${PHOTONSHOOT:-build/photonshoot}
TOOL=${VARIANCE_BINS:-build/variance_bins}
JOBS=${JOBS:-1}
SEEDS=${SEEDS:-$def_seeds}
SCENES=${SCENES:-door darkroom}
METHODS=${METHODS:-ups rapt ours-mh}
ITERATIONS=${ITERATIONS:-$def_iterations}
OUT=${RESULTS_DIR:-$def_out}
if [ "$variant" = scaled ]; then REF_DIR=${REF_DIR:-scenes/reference-scaled}; else REF_DIR=${REF_DIR:-scenes}; fi
CHECKPOINTS=${CHECKPOINTS:-$(awk -v n="$ITERATIONS" 'BEGIN { for (i = 16; i <= n; i *= 4) s = s (s == "" ? "" : " ") i; if (s == "") s = n; print s }')}
MAP_SEED=${MAP_SEED:-${SEEDS%% *}}
for m in $METHODS; do method_flags "$m" >/dev/null || exit 2; done
in_list ups "$METHODS" || { echo "variance_mechanism.sh: METHODS must include ups (the ratios are to UPS)" >&2; exit 2; }
in_list ours-mh "$METHODS" || { echo "variance_mechanism.sh: METHODS must include ours-mh (its maps bin the pixels)" >&2; exit 2; }
for c in $CHECKPOINTS; do
  { [ "$c" -ge 1 ] && [ "$c" -le "$ITERATIONS" ] && [ $((c & (c - 1))) = 0 ]; } 2>/dev/null ||
    { echo "variance_mechanism.sh: checkpoint '$c' is not a power of 2 in [1, $ITERATIONS] (render --reference writes those)" >&2; exit 2; }
done
SCENE_LINES=$(variant_scenes "$variant" | grep -E '^(door|darkroom) ')
for s in $SCENES; do grep -q "^$s " <<<"$SCENE_LINES" || { echo "variance_mechanism.sh: scene '$s': door or darkroom" >&2; exit 2; }; done
[ "${DRY_RUN:-0}" = 1 ] || [ -x "$BIN" ] || { echo "variance_mechanism.sh: $BIN not found; build first (make build)" >&2; exit 1; }
mkdir -p "$OUT/runs"

declare -A REF=([door]=- [darkroom]=-)
[ "${DRY_RUN:-0}" = 1 ] || find_references "$variant" "$REF_DIR" "$OUT/references" "$SCENE_LINES"

run_dir() { echo "$OUT/runs/$1_i${ITERATIONS}_$2_s$3"; }

# The runs, seed by seed: every run dumps (ours' maps, every method's
# photon distribution) and keeps the checkpoints reported.
jobs_file=$OUT/jobs.txt
: > "$jobs_file"
for seed in $SEEDS; do
  while read -r scene w h photons exposure _budgets; do
    in_list "$scene" "$SCENES" || continue
    for method in $METHODS; do
      echo "$(run_dir "$scene" "$method" "$seed") scenes/$scene.gltf ${REF[$scene]} $w $h $photons $exposure 0 $method $seed 1" >> "$jobs_file"
    done
  done <<<"$SCENE_LINES"
done
# Machine time of the runs still to do, from the CPU seconds per iteration
# measured at the scaled settings (issue 27: Door ups 0.0111, rapt 0.0269,
# ours-mh 0.0274; Dark Room 0.0077, 0.0130, 0.0133), scaled by pixels
# times photons for other settings.
todo=$(while read -r dir scene _ w h photons _ _ method _; do
         [ -f "$dir/final.csv" ] && [ -f "$dir/command.txt" ] && continue
         echo "$scene $method $w $h $photons"
       done < "$jobs_file" |
       awk -v n="$ITERATIONS" '{ d = ($1 ~ /door/); c = ($2 == "ups") ? (d ? 0.0111 : 0.0077) : (($2 == "rapt") ? (d ? 0.0269 : 0.0130) : (d ? 0.0274 : 0.0133))
                                 s += n * c * ($3 * $4 * $5) / (160 * 120 * (d ? 12500 : 6250)); k++ }
                               END { printf "%d %.0f\n", k, s }')
read -r n_todo todo_seconds <<<"$todo"
echo "== mechanism ($variant): $(wc -l < "$jobs_file") runs (seeds $SEEDS; scenes $SCENES; methods $METHODS; $ITERATIONS iterations), $n_todo still to do: $(machine_time "$todo_seconds") (estimated)"
if [ "${DRY_RUN:-0}" = 1 ]; then rm -f "$jobs_file"; exit 0; fi
t0=$(date +%s)
if [ "${REPORT_ONLY:-0}" != 1 ]; then
  check_binary "$OUT" || { rm -f "$jobs_file"; exit 2; }
  RUN_ITERATIONS=$ITERATIONS KEEP_ITERATIONS=$CHECKPOINTS run_jobs < "$jobs_file"
fi
rm -f "$jobs_file"
runs_wall=$(( $(date +%s) - t0 ))

# The report.
[ -x "$TOOL" ] || { echo "variance_mechanism.sh: $TOOL not found; build first (make build)" >&2; exit 1; }
# The break-even is also extrapolated to each scene's shortest budget.
budgets=$(awk '{ split($6, b, ","); printf "%s%s:%s", (NR > 1 ? " " : ""), $1, b[1] }' <<<"$SCENE_LINES")
bash "$here/mechanism_report.sh" "$OUT" "$TOOL" "$ITERATIONS" "$MAP_SEED" "$SCENES" "$METHODS" "$SEEDS" "$CHECKPOINTS" "${REF[door]}" "${REF[darkroom]}" "$budgets"
# The run information of the runs made (a report alone leaves it).
[ "${REPORT_ONLY:-0}" = 1 ] && { echo "== done: $OUT/mechanism.md"; exit 0; }
{
  echo "# Run information (mechanism at equal iterations, $variant)"
  echo
  echo "- command: \`tests/experiments/variance_mechanism.sh $variant\` (JOBS=$JOBS, SEEDS=\"$SEEDS\", ITERATIONS=$ITERATIONS, CHECKPOINTS=\"$CHECKPOINTS\", MAP_SEED=$MAP_SEED)"
  echo "- the binary of every run (binary.txt): \`$(txt_value "$OUT/binary.txt" binary)\`, md5 $(txt_value "$OUT/binary.txt" md5), modified $(txt_value "$OUT/binary.txt" modified), built from: $(sed -n 's/^source: //p' "$OUT/binary.txt"); photonshoot $(awk -F'"' '$2 == "version" { print $4; exit }' "$(run_dir "${SCENES%% *}" ups "${SEEDS%% *}")/stats.json")"
  echo "- the checkout at commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown) when this file was written"
  echo "- machine: $(nproc) cores, $(uname -m), load average at the end $(cut -d' ' -f1-3 /proc/loadavg); runs at once: $JOBS (each single-threaded); $n_todo runs made in $runs_wall s wall clock, $(awk -F, 'NR > 1 && $5 != "-" { s += $5 } END { printf "%.0f", s }' "$OUT/cost.csv") s of CPU for all the runs of the tables (cost.csv)"
  echo "- references: ${REF[door]}, ${REF[darkroom]}"
} > "$OUT/run_info.md"
echo "== done: $OUT/mechanism.md"
