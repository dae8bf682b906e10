#!/usr/bin/env bash
# make experiments-sweep: each method at its best settings (issue 15). At
# equal time on the Door and the Dark Room, every SPPM method with photons
# per pass at 1/4, 1 and 4 times the variant's setting and R_0 at 1, 2 and
# 4 pixel footprints (the default R_0 is 4: --radius 0), r_vis following
# R_0 (--visibility-radius = --radius: ours' target U, and every method's
# shares under r_vis); the path tracer (no photons, no radius) at its one
# setting beside them. Several seeds each.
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
# whole scaled sweep: 2 scenes x 5 methods x 9 settings x 3 seeds + pt 2 x 3
# = 276 runs x 37.5 s = 2.9 h of machine time (1.5 h wall with JOBS=2).
# Split it into stretches with the subsets below (the runs resume: a
# finished run, its final.csv written, is kept; an interrupted one starts
# over): e.g. SCENES=door, then SCENES=darkroom (1.4 h of machine each);
# METHODS="ups rapt ours-mh pt" (1.75 h), then METHODS="rapt-paper
# ours-paper" (1.1 h). Set DRY_RUN=1 to print the plan and its time only.
#
# Environment: JOBS (runs at once, default 2), SCENES (door darkroom),
# SEEDS (the variant's: quick 1 2, else 1 2 3), METHODS (ups rapt
# rapt-paper ours-paper ours-mh pt), PHOTON_FACTORS (0.25 1 4), FOOTPRINTS
# (1 2 4), BUDGET, RESULTS_DIR (notes/results/<variant>, scaled: scaled-v2), REF_DIR (as
# run_experiments.sh), PHOTONSHOOT, DRY_RUN.
#
# Output, under notes/results/<variant>/: sweep/runs/<scene>_<budget>s_<method>_p<factor>_r<footprints>_s<seed>/
# (as run_experiments.sh's runs, no dump), sweep/manifest.tsv, sweep.csv
# (one row per finished run: its image at the budget) and sweep_best.md
# (sweep_summary.sh: each method's best setting and its RMSE).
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
OUT=${RESULTS_DIR:-$(variant_results_dir "$variant")}
if [ "$variant" = scaled ]; then REF_DIR=${REF_DIR:-scenes/reference-scaled}; else REF_DIR=${REF_DIR:-scenes}; fi
RUN_SCENES=${SCENES:-door darkroom}
RUN_SEEDS=${SEEDS:-$(variant_seeds "$variant")}
RUN_METHODS=${METHODS:-$ALL_METHODS}
for m in $RUN_METHODS; do method_flags "$m" >/dev/null || exit 2; done
PHOTON_FACTORS=${PHOTON_FACTORS:-0.25 1 4}
FOOTPRINTS=${FOOTPRINTS:-1 2 4}
for s in $RUN_SCENES; do case $s in door|darkroom) ;; *) echo "sweep.sh: scene '$s': the sweep is on door and darkroom" >&2; exit 2 ;; esac; done
# The tables cover the whole sweep of the variant, and the subset asked for.
SEEDS_ALL=$(union_list "$(variant_seeds "$variant")" "$RUN_SEEDS")
METHODS_ALL=$(union_list "$ALL_METHODS" "$RUN_METHODS")
SCENE_LINES=$(variant_scenes "$variant" | grep -E '^(door|darkroom) ')
sweep=$OUT/sweep
mkdir -p "$sweep/runs"

declare -A REF=([door]=- [darkroom]=-)
[ "${DRY_RUN:-0}" = 1 ] || find_references "$variant" "$REF_DIR" "$OUT/references" "$SCENE_LINES"

# The default R_0 of a scene at its resolution (four footprints): one eye
# pass and one photon, kept in sweep/r0_<scene>.txt.
default_r0() {
  local scene=$1 w=$2 h=$3 f=$sweep/r0_$1.txt tmp
  if [ ! -s "$f" ]; then
    tmp=$(mktemp -d)
    "$BIN" render "scenes/$scene.gltf" --method ups --photons 1 --iterations 1 --width "$w" --height "$h" --quiet \
      --stats "$tmp/s.json" --out "$tmp/r.exr" > /dev/null
    json_number "$tmp/s.json" initial_radius > "$f.tmp" && mv "$f.tmp" "$f"
    rm -rf "$tmp"
  fi
  cat "$f"
}

manifest=$sweep/manifest.tsv
# A dry run finds no references: its manifest goes to a temporary file, so
# that it never overwrites the one of the runs made.
if [ "${DRY_RUN:-0}" = 1 ]; then manifest=$(mktemp); trap 'rm -f "$manifest"' EXIT; fi
printf 'scene\tbudget_seconds\tmethod\tseed\twidth\theight\tphotons\texposure\treference\tdir\tphoton_factor\tfootprints\tradius\n' > "$manifest"
jobs_file=$sweep/jobs.txt
: > "$jobs_file"
door_budgets=$(variant_scenes "$variant" | awk '$1 == "door" { print $6 }')
while read -r scene w h photons exposure _budgets; do
  budget=${BUDGET:-${door_budgets%%,*}}
  r0=$(default_r0 "$scene" "$w" "$h")
  for method in $METHODS_ALL; do
    if [ "$method" = pt ]; then factors=1; fps=-; else factors=$PHOTON_FACTORS; fps=$FOOTPRINTS; fi
    for pf in $factors; do
      for fp in $fps; do
        for seed in $SEEDS_ALL; do
          if [ "$method" = pt ]; then
            n=0; radius=-; flags=(); tag=${scene}_${budget}s_pt_s$seed
          else
            n=$(awk -v p="$photons" -v f="$pf" 'BEGIN { printf "%d", p * f + 0.5 }')
            radius=$(awk -v r="$r0" -v k="$fp" 'BEGIN { printf "%.9g", r * k / 4 }')
            flags=(--radius "$radius" --visibility-radius "$radius"); tag=${scene}_${budget}s_${method}_p${pf}_r${fp}_s$seed
          fi
          dir=$sweep/runs/$tag
          printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$scene" "$budget" "$method" "$seed" "$w" "$h" "$n" \
            "$exposure" "${REF[$scene]}" "$dir" "$pf" "$fp" "$radius" >> "$manifest"
          in_list "$scene" "$RUN_SCENES" && in_list "$method" "$RUN_METHODS" && in_list "$seed" "$RUN_SEEDS" &&
            echo "$dir scenes/$scene.gltf ${REF[$scene]} $w $h $n $exposure $budget $method $seed 0 ${flags[*]}" >> "$jobs_file"
        done
      done
    done
  done
done <<<"$SCENE_LINES"

read -r n_todo todo_seconds < <(pending_seconds < "$jobs_file")
read -r n_all all_seconds < <(tail -n +2 "$manifest" | awk -F'\t' '{ print $10, $1, $9, $5, $6, $7, $8, $2 }' | pending_seconds)
echo "== sweep ($variant): $(wc -l < "$jobs_file") runs asked (scenes $RUN_SCENES; seeds $RUN_SEEDS; methods $RUN_METHODS), $n_todo still to do: $(machine_time "$todo_seconds")"
echo "   the whole sweep has $n_all runs still to do: $(machine_time "$all_seconds")"
if [ "${DRY_RUN:-0}" = 1 ]; then rm -f "$jobs_file"; exit 0; fi
run_jobs < "$jobs_file"
rm -f "$jobs_file"
bash "$here/sweep_summary.sh" "$OUT"
