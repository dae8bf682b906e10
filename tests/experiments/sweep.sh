#!/usr/bin/env bash
# make experiments-sweep: each method at its best settings (issues 15 and
# 27). At equal time on the Door and the Dark Room, every SPPM method with
# photons per pass at 1/4, 1, 4 and 16 times the variant's setting and R_0
# at 0.5, 1, 2, 4 and 8 pixel footprints (the default R_0 is 4: --radius 0),
# r_vis following R_0 (--visibility-radius = --radius: ours' target U, and
# every method's shares under r_vis); the path tracer (no photons, no
# radius) at its one setting beside them. Several seeds each.
#
#   tests/experiments/sweep.sh quick|scaled|full
#
# Budget: the variant's shortest Door budget, for both scenes (scaled
# 37.5 s, quick 2 s; full 600 s). A best setting is best at that time (a
# longer budget may favour a smaller R_0); BUDGET (seconds) sets another.
# R_0 in metres: the default one (four footprints, from one eye pass;
# sweep/r0_<scene>.txt) times FOOTPRINTS / 4.
#
# Machine time: printed before the runs (runs still to do x budget). The
# whole scaled sweep: 2 scenes x 3 methods x 20 settings x 3 seeds + pt 2 x
# 3 = 366 runs x 37.5 s = 3.8 h of machine time (1.9 h wall with JOBS=2).
# sweep_summary.sh then says, for each method, whether its best setting has
# a worse neighbour on every side, and names the side where it has none;
# a grid is extended by running the missing side only, e.g.
# PHOTON_FACTORS=64 METHODS=rapt SCENES=door (its cells join the tables:
# the manifest keeps every finished cell of earlier runs of this folder).
# Split a run into stretches with the subsets below (the runs resume: a
# finished run, its final.csv written, is kept; an interrupted one starts
# over): e.g. SCENES=door, then SCENES=darkroom (1.9 h of machine each).
# Set DRY_RUN=1 to print the plan and its time only.
#
# Environment: JOBS (runs at once, default 2), SCENES (door darkroom),
# SEEDS (the variant's: quick 1 2, else 1 2 3), METHODS (ups rapt ours-mh pt;
# any of runs_lib.sh's, e.g. rapt-paper ours-paper), PHOTON_FACTORS
# (0.25 1 4 16), FOOTPRINTS (0.5 1 2 4 8), BUDGET, RESULTS_DIR
# (notes/results/<variant>, scaled: scaled-v3; the second run's sweep of
# issue 15, by an older binary, is in scaled-v2), REF_DIR (as
# run_experiments.sh), PHOTONSHOOT, PHOTONSHOOT_SOURCE (what the binary was
# built from, for sweep/binary.txt: one binary per folder, runs_lib.sh's
# check_binary), DRY_RUN.
#
# Output, under RESULTS_DIR: sweep/runs/<scene>_<budget>s_<method>_p<factor>_r<footprints>_s<seed>/
# (as run_experiments.sh's runs, no dump), sweep/manifest.tsv,
# sweep/binary.txt, sweep/run_info.md, sweep.csv
# (one row per finished run: its image at the budget), sweep_best.md and
# sweep_best.csv (sweep_summary.sh: each method's best setting, its RMSE
# and its neighbours).
set -euo pipefail
cd "$(dirname "$0")/../.."
here=tests/experiments
# shellcheck source=tests/experiments/runs_lib.sh
. "$here/runs_lib.sh"

variant=${1:-}
case "$variant" in
  quick|scaled|full) ;;
  *) echo "usage: $0 quick|scaled|full" >&2; exit 2 ;;
esac
BIN=${PHOTONSHOOT:-build/photonshoot}
[ -x "$BIN" ] || { echo "sweep.sh: $BIN not found; build first (make build)" >&2; exit 1; }
JOBS=${JOBS:-2}
OUT=${RESULTS_DIR:-$(sweep_results_dir "$variant")}
if [ "$variant" = scaled ]; then REF_DIR=${REF_DIR:-scenes/reference-scaled}; else REF_DIR=${REF_DIR:-scenes}; fi
RUN_SCENES=${SCENES:-door darkroom}
RUN_SEEDS=${SEEDS:-$(variant_seeds "$variant")}
SWEEP_METHODS="ups rapt ours-mh pt"
RUN_METHODS=${METHODS:-$SWEEP_METHODS}
for m in $RUN_METHODS; do method_flags "$m" >/dev/null || exit 2; done
PHOTON_FACTORS=${PHOTON_FACTORS:-0.25 1 4 16}
FOOTPRINTS=${FOOTPRINTS:-0.5 1 2 4 8}
for x in $PHOTON_FACTORS $FOOTPRINTS; do
  awk -v x="$x" 'BEGIN { exit !(x ~ /^[0-9]*\.?[0-9]+$/ && x + 0 > 0) }' ||
    { echo "sweep.sh: photon factor or footprints '$x': a positive number" >&2; exit 2; }
done
for s in $RUN_SCENES; do case $s in door|darkroom) ;; *) echo "sweep.sh: scene '$s': the sweep is on door and darkroom" >&2; exit 2 ;; esac; done
# The tables cover the whole sweep of the variant, and the subset asked for.
SEEDS_ALL=$(union_list "$(variant_seeds "$variant")" "$RUN_SEEDS")
METHODS_ALL=$(union_list "$SWEEP_METHODS" "$RUN_METHODS")
SCENE_LINES=$(variant_scenes "$variant" | grep -E '^(door|darkroom) ')
sweep=$OUT/sweep
mkdir -p "$sweep/runs"

declare -A REF=([door]=- [darkroom]=-)
[ "${DRY_RUN:-0}" = 1 ] || find_references "$variant" "$REF_DIR" "$OUT/references" "$SCENE_LINES"
[ "${DRY_RUN:-0}" = 1 ] || check_binary "$sweep"

manifest=$sweep/manifest.tsv
# A dry run finds no references: its manifest goes to a temporary file, so
# that it never overwrites the one of the runs made. The cells of this
# grid are written after the finished cells of earlier grids (other factors
# or footprints), which stay in the tables.
new_rows=$(mktemp)
if [ "${DRY_RUN:-0}" = 1 ]; then manifest=$(mktemp); trap 'rm -f "$manifest" "$new_rows"' EXIT; else trap 'rm -f "$new_rows"' EXIT; fi
jobs_file=$sweep/jobs.txt
: > "$jobs_file"
door_budgets=$(variant_scenes "$variant" | awk '$1 == "door" { print $6 }')
while read -r scene w h photons exposure _budgets; do
  budget=${BUDGET:-${door_budgets%%,*}}
  r0=-
  [ "${DRY_RUN:-0}" = 1 ] && [ ! -s "$sweep/r0_$scene.txt" ] || r0=$(default_r0 "scenes/$scene.gltf" "$w" "$h" "$sweep/r0_$scene.txt")
  for method in $METHODS_ALL; do
    if [ "$method" = pt ]; then factors=1; fps=-; else factors=$PHOTON_FACTORS; fps=$FOOTPRINTS; fi
    for pf in $factors; do
      for fp in $fps; do
        for seed in $SEEDS_ALL; do
          if [ "$method" = pt ]; then
            n=0; radius=-; flags=(); tag=${scene}_${budget}s_pt_s$seed
          else
            n=$(awk -v p="$photons" -v f="$pf" 'BEGIN { printf "%d", p * f + 0.5 }')
            radius=$(footprint_radius "$r0" "$fp")
            flags=(--radius "$radius" --visibility-radius "$radius"); tag=${scene}_${budget}s_${method}_p${pf}_r${fp}_s$seed
          fi
          dir=$sweep/runs/$tag
          printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$scene" "$budget" "$method" "$seed" "$w" "$h" "$n" \
            "$exposure" "${REF[$scene]}" "$dir" "$pf" "$fp" "$radius" >> "$new_rows"
          in_list "$scene" "$RUN_SCENES" && in_list "$method" "$RUN_METHODS" && in_list "$seed" "$RUN_SEEDS" &&
            echo "$dir scenes/$scene.gltf ${REF[$scene]} $w $h $n $exposure $budget $method $seed 0 ${flags[*]}" >> "$jobs_file"
        done
      done
    done
  done
done <<<"$SCENE_LINES"
{
  printf 'scene\tbudget_seconds\tmethod\tseed\twidth\theight\tphotons\texposure\treference\tdir\tphoton_factor\tfootprints\tradius\n'
  if [ -f "$sweep/manifest.tsv" ]; then
    tail -n +2 "$sweep/manifest.tsv" | awk -F'\t' 'NR == FNR { new[$10] = 1; next }
      !($10 in new) { print $10 }' "$new_rows" - | while read -r d; do
      if [ -f "$d/final.csv" ] && [ -f "$d/command.txt" ]; then awk -F'\t' -v d="$d" '$10 == d { print; exit }' "$sweep/manifest.tsv"; fi
    done
  fi
  cat "$new_rows"
} > "$manifest.tmp"
mv "$manifest.tmp" "$manifest"

read -r n_todo todo_seconds < <(pending_seconds < "$jobs_file")
read -r n_all all_seconds < <(tail -n +2 "$manifest" | awk -F'\t' '{ print $10, $1, $9, $5, $6, $7, $8, $2 }' | pending_seconds)
echo "== sweep ($variant): $(wc -l < "$jobs_file") runs asked (scenes $RUN_SCENES; seeds $RUN_SEEDS; methods $RUN_METHODS), $n_todo still to do: $(machine_time "$todo_seconds")"
echo "   the whole sweep has $n_all runs still to do: $(machine_time "$all_seconds")"
if [ "${DRY_RUN:-0}" = 1 ]; then rm -f "$jobs_file"; exit 0; fi
t0=$(date +%s)
run_jobs < "$jobs_file"
rm -f "$jobs_file"
bash "$here/sweep_summary.sh" "$OUT"
{
  echo "# Run information (the settings sweep, $variant)"
  echo
  echo "Of the last invocation; the runs of earlier ones are kept beside its own (manifest.tsv)."
  echo
  echo "- command: \`tests/experiments/sweep.sh $variant\` (JOBS=$JOBS, SCENES=\"$RUN_SCENES\", SEEDS=\"$RUN_SEEDS\", METHODS=\"$RUN_METHODS\", PHOTON_FACTORS=\"$PHOTON_FACTORS\", FOOTPRINTS=\"$FOOTPRINTS\", BUDGET=${BUDGET:-${door_budgets%%,*}})"
  echo "- the binary of every run (binary.txt): \`$(txt_value "$sweep/binary.txt" binary)\`, md5 $(txt_value "$sweep/binary.txt" md5), modified $(txt_value "$sweep/binary.txt" modified), built from: $(sed -n 's/^source: //p' "$sweep/binary.txt")"
  echo "- the checkout at commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown) when this file was written"
  echo "- machine: $(nproc) cores, $(uname -m), load average at the end $(cut -d' ' -f1-3 /proc/loadavg); runs at once: $JOBS (each single-threaded); $n_todo runs in $(( $(date +%s) - t0 )) s wall clock"
} > "$sweep/run_info.md"
