#!/usr/bin/env bash
# make experiments-hard-door: the Door opened 3 degrees instead of 17, so
# that UPS's visible share falls to the paper's (about 1.4 % under r_vis at
# 160x120, the paper's 1.2-1.5 %): a check of notes/results.md's break-even
# argument. Every method of the experiments (runs_lib.sh: ups, rapt,
# rapt-paper, ours-paper, ours-mh, pt) at the variant's longest Door budget,
# several seeds; the reference a path tracer; the tables and plots of
# summarize.sh and make_plots.sh.
#
#   tests/experiments/hard_door.sh [quick|scaled] [OUT_DIR]
#       (default scaled, into notes/results/scaled-v2/hard_door; runs_lib.sh,
#       variant_results_dir; with SETTINGS=best into
#       notes/results/scaled-v3/hard_door_best, sweep_results_dir)
#
# SETTINGS=best (issue 27): each method at its best setting of the sweep
# on the Door (BEST_FROM, default the variant's sweep_best.csv of
# sweep_summary.sh, its first Door row: the shortest budget swept): its photons per
# pass factor times this variant's photons, R_0 and r_vis at its
# footprints times this scene's own default R_0 over 4; the methods of the
# sweep (ups rapt ours-mh pt) unless METHODS says otherwise. The runs'
# names carry the setting (door_225s_rapt_p16_r2_s1). scaled: 4 methods x
# 3 seeds x 225 s = 45 min of machine time, about 23 min wall with JOBS=2,
# plus the reference.
#
# scaled: 160x120, 12.5K photons per pass, 225 s per run, seeds 1 2 3, the
# reference 16384 spp (~8 min of one core, rendered first so that it does
# not share the machine with the runs; kept once made). 6 methods x 3 seeds
# x 225 s = 1.1 h of machine time, about 40 min wall clock with JOBS=2, plus
# the reference. quick: 80x60, 20K photons, 8 s, seeds 1 2, reference 1024 spp.
# Resumes like run_experiments.sh (finished runs are kept).
#
# Environment: BUDGET (seconds per run), SPP (reference), SEEDS, METHODS
# (subsets, as run_experiments.sh), JOBS (default 2), SETTINGS (default or
# best), BEST_FROM, PHOTONSHOOT, GENERATE_SCENES (binaries),
# PHOTONSHOOT_SOURCE (for binary.txt, with SETTINGS=best: one binary per
# folder, runs_lib.sh's check_binary), DRY_RUN (the plan and its machine
# time only).
set -euo pipefail
cd "$(dirname "$0")/../.."
here=tests/experiments
# shellcheck source=tests/experiments/runs_lib.sh
. "$here/runs_lib.sh"
variant=${1:-scaled}
case "$variant" in
  quick) w=80 h=60 photons=20000 budget=${BUDGET:-8} spp=${SPP:-1024} ;;
  scaled) w=160 h=120 photons=12500 budget=${BUDGET:-225} spp=${SPP:-16384} ;;
  *) echo "usage: $0 [quick|scaled] [OUT_DIR]" >&2; exit 2 ;;
esac
SETTINGS=${SETTINGS:-default}
case "$SETTINGS" in
  default) OUT=${2:-$(variant_results_dir "$variant")/hard_door}; base_methods=$ALL_METHODS ;;
  best) OUT=${2:-$(sweep_results_dir "$variant")/hard_door_best}; base_methods="ups rapt ours-mh pt"
        BEST_FROM=${BEST_FROM:-$(sweep_results_dir "$variant")/sweep_best.csv} ;;
  *) echo "hard_door.sh: SETTINGS '$SETTINGS': default or best" >&2; exit 2 ;;
esac
BIN=${PHOTONSHOOT:-build/photonshoot}
GEN=${GENERATE_SCENES:-build/generate_scenes}
JOBS=${JOBS:-2}
for b in "$BIN" "$GEN"; do [ -x "$b" ] || { echo "hard_door.sh: $b not found; build first (make build)" >&2; exit 1; }; done
RUN_SEEDS=${SEEDS:-$(variant_seeds "$variant")}
RUN_METHODS=${METHODS:-$base_methods}
for m in $RUN_METHODS; do method_flags "$m" >/dev/null || exit 2; done
SEEDS=$(union_list "$(variant_seeds "$variant")" "$RUN_SEEDS")
METHODS=$(union_list "$base_methods" "$RUN_METHODS")
# Each method's best Door setting: "factor footprints" from BEST_FROM.
declare -A BEST
if [ "$SETTINGS" = best ]; then
  [ -f "$BEST_FROM" ] || { echo "hard_door.sh: $BEST_FROM not found (run the sweep first: make experiments-sweep)" >&2; exit 1; }
  for m in $METHODS; do
    [ "$m" = pt ] && continue
    BEST[$m]=$(awk -F, -v m="$m" '$1 == "door" && $3 == m { print $4, $5; exit }' "$BEST_FROM")
    [ -n "${BEST[$m]}" ] || ! in_list "$m" "$RUN_METHODS" || { echo "hard_door.sh: $BEST_FROM has no Door row for $m" >&2; exit 1; }
  done
fi
[ "${DRY_RUN:-0}" = 1 ] || [ "$SETTINGS" != best ] || check_binary "$OUT"
mkdir -p "$OUT/runs"
scene=$OUT/door.gltf
[ -f "$scene" ] || "$GEN" "$OUT" --door-angle 3 --only door > /dev/null
ref=$OUT/reference.exr
if [ ! -f "$ref" ] || [ "$(txt_value "$OUT/reference.txt" spp)" != "$spp" ]; then
  [ "${DRY_RUN:-0}" = 1 ] && echo "== reference still to render: pt ${w}x${h}, $spp spp (scaled: about 6 min of one core)"
fi
if [ "${DRY_RUN:-0}" != 1 ] && { [ ! -f "$ref" ] || [ "$(txt_value "$OUT/reference.txt" spp)" != "$spp" ]; }; then
  echo "== reference: pt ${w}x${h}, $spp spp"
  "$BIN" render "$scene" --method pt --spp "$spp" --seed 7 --width "$w" --height "$h" --exposure -1 --quiet --out "$ref" > "$OUT/reference.log" 2>&1
  printf 'scene: door, opened 3 degrees\nmethod: pt\nwidth: %s\nheight: %s\nspp: %s\n' "$w" "$h" "$spp" > "$OUT/reference.txt"
fi

manifest=$OUT/manifest.tsv
printf 'scene\tbudget_seconds\tmethod\tseed\twidth\theight\tphotons\texposure\treference\tdir\n' > "$manifest"
jobs_file=$OUT/jobs.txt
: > "$jobs_file"
first_seed=${SEEDS%% *}
r0=-
[ "$SETTINGS" = best ] && r0=$(default_r0 "$scene" "$w" "$h" "$OUT/r0_door.txt")
for method in $METHODS; do
  n=$photons flags=() tag=$method
  if [ "$SETTINGS" = best ] && [ "$method" != pt ]; then
    [ -n "${BEST[$method]}" ] || continue  # not swept and not asked for
    read -r pf fp <<<"${BEST[$method]}"
    n=$(awk -v p="$photons" -v f="$pf" 'BEGIN { printf "%d", p * f + 0.5 }')
    radius=$(footprint_radius "$r0" "$fp")
    flags=(--radius "$radius" --visibility-radius "$radius") tag=${method}_p${pf}_r$fp
  fi
  for seed in $SEEDS; do
    dump=0; [ "$seed" = "$first_seed" ] && dump=1
    dir=$OUT/runs/door_${budget}s_${tag}_s$seed
    printf 'door\t%s\t%s\t%s\t%s\t%s\t%s\t-1\t%s\t%s\n' "$budget" "$method" "$seed" "$w" "$h" "$n" "$ref" "$dir" >> "$manifest"
    in_list "$method" "$RUN_METHODS" && in_list "$seed" "$RUN_SEEDS" &&
      echo "$dir $scene $ref $w $h $n -1 $budget $method $seed $dump ${flags[*]}" >> "$jobs_file"
  done
done
read -r n_todo todo_seconds < <(pending_seconds < "$jobs_file")
echo "== hard door ($variant, $SETTINGS settings): $(wc -l < "$jobs_file") runs (seeds $RUN_SEEDS; methods $RUN_METHODS), $n_todo still to do: $(machine_time "$todo_seconds")"
if [ "${DRY_RUN:-0}" = 1 ]; then rm -f "$jobs_file"; exit 0; fi
run_jobs < "$jobs_file"
rm -f "$jobs_file"
bash "$here/summarize.sh" "$OUT"
if command -v gnuplot > /dev/null; then bash "$here/make_plots.sh" "$OUT"; else echo "hard_door.sh: no gnuplot, no plots (make experiment-deps)" >&2; fi
cat "$OUT/equal_time.md"
