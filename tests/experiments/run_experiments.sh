#!/usr/bin/env bash
# make experiments / make experiments-quick: the paper's Section 5 on the
# three scenes (issue #5, item 2). Every method at equal time budgets,
# several seeds each; then the tables, plots and figures.
#
#   tests/experiments/run_experiments.sh quick|scaled|full
#
# Methods, the defaults (which converge) beside the published choices
# (--paper; notes/metropolis.md): ups (uniform shooting), rapt (RAPT with
# its per-pass visible share), rapt-paper (its running share, as
# published), ours-paper (the paper's method as published: its exchange,
# f frozen after 10 passes), ours-mh (the defaults: the exchange that keeps
# F invariant, f running; notes/equations.md, "Replica exchange"), and pt,
# the path tracer at the same budget (rounds of one path per pixel,
# render --method pt --seconds; its convergence CSV has photon_paths 0).
#
# Variants:
#   quick  80x60 (Cornell 64x64), a tenth of the paper's photons per pass,
#          budgets Door 2 s and 8 s, Dark Room 8 s, Cornell 4 s, seeds 1 2.
#          References: scenes/reference_<scene>.exr when it has this
#          resolution, else a quick one rendered here (make_references.sh
#          --profile quick, ~2 min). 6 methods x 2 seeds x 22 s = 4.4 min of
#          runs: about 4 min on 2 cores with the references.
#   scaled the full experiment with a sixteenth of its pixels, of its photons
#          per pass and of its budgets: 160x120 (Cornell 128x128), 12.5K /
#          6.25K / 3.125K photons per pass, budgets Door 37.5 s and 225 s,
#          Dark Room 225 s, Cornell 112.5 s, seeds 1 2 3. Every stage costs
#          in proportion to pixels or photons, so each run does about as many
#          iterations, with as many photons per pixel, as the full run would:
#          the same regime in a sixteenth of the time (notes/results.md says
#          where this holds). Needs scenes/reference-scaled/ (make
#          references-scaled, ~32 min). 6 methods x 3 seeds x 600 s = 3 h of
#          runs: about 90 min wall clock with JOBS=2. Resumes like full; in
#          two stretches under 2.5 h: SEEDS="1 2" then SEEDS=3.
#   full   the paper's settings: 640x480 (Cornell 512x512, Table 1) with
#          200K / 100K / 50K photons per pass, budgets Door 10 and 60 min,
#          Dark Room 60 min, Cornell 30 min, seeds 1 2 3; needs
#          scenes/reference_<scene>.exr (make references). 5 methods x 3
#          seeds x 160 min = 48 h of runs (6 methods): about 24 h wall clock with JOBS=2.
#          Runs already finished (their final.csv exists) are kept, so an
#          interrupted full run resumes; delete notes/results/full/runs to
#          start over.
#
# Environment: JOBS (runs at once, default 2; each run is single-threaded),
# RESULTS_DIR (instead of notes/results/<variant>, scaled: scaled-v2), REF_DIR (instead of
# scenes/, or scenes/reference-scaled/ for scaled: where the references are
# looked for),
# SEEDS (e.g. "1 2 3 4 5"), SCENES (e.g. "door"), METHODS (e.g. "pt ups"):
# run only these (the tables still cover every finished run of the variant's
# seeds, scenes and methods, and of these), TIME_SCALE (multiplies every budget; 0.25 gives
# a 4 h full run at the paper's resolution), PHOTONSHOOT (the binary),
# KEEP_CHECKPOINTS=1 (keep the EXR of every checkpoint; deleted by default,
# a full run would leave about 1.5 GB).
#
# Output, under notes/results/<variant>/: runs/<scene>_<budget>s_<method>_s<seed>/
# (image, stats.json, convergence CSV, final.csv; dump/ for the first seed),
# manifest.tsv, errors.csv, table1.md, time_to_rmse.md, plots/, figures/,
# run_info.md. Time-budgeted runs are deterministic only up to the number of
# iterations that fit the budget: the seeds are fixed, the machine is not.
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
[ -x "$BIN" ] || { echo "run_experiments.sh: $BIN not found; build first (make build)" >&2; exit 1; }
JOBS=${JOBS:-2}
TIME_SCALE=${TIME_SCALE:-1}
OUT=${RESULTS_DIR:-$(variant_results_dir "$variant")}
if [ "$variant" = scaled ]; then REF_DIR=${REF_DIR:-scenes/reference-scaled}; else REF_DIR=${REF_DIR:-scenes}; fi
# What runs (the subset asked for) and what the tables cover (the
# variant's whole set, and the subset).
RUN_SEEDS=${SEEDS:-$(variant_seeds "$variant")}
RUN_METHODS=${METHODS:-$ALL_METHODS}
for m in $RUN_METHODS; do method_flags "$m" >/dev/null || exit 2; done
RUN_SCENES=${SCENES:-door darkroom cornell}
SEEDS=$(union_list "$(variant_seeds "$variant")" "$RUN_SEEDS")
METHODS=$(union_list "$ALL_METHODS" "$RUN_METHODS")
SCENES=$(variant_scenes "$variant")
for s in $RUN_SCENES; do grep -q "^$s " <<<"$SCENES" || { echo "run_experiments.sh: unknown scene '$s' (door darkroom cornell)" >&2; exit 2; }; done

wall_start=$(date +%s)
mkdir -p "$OUT"
# Finished runs are kept (resume); make experiments-quick starts over.
mkdir -p "$OUT/runs" "$OUT/references"

# 1. References: REF_DIR's (the committed ones in scenes/) when the
#    resolution matches, else (quick only) one rendered here.
echo "== references"
declare -A REF
find_references "$variant" "$REF_DIR" "$OUT/references" "$SCENES"
for scene in door darkroom cornell; do echo "  $scene: ${REF[$scene]}"; done

# 2. The runs, JOBS at a time. The first seed of each (scene, budget,
#    method) also dumps its maps and photon distribution (Fig. 2, 3 (c)).
manifest=$OUT/manifest.tsv
printf 'scene\tbudget_seconds\tmethod\tseed\twidth\theight\tphotons\texposure\treference\tdir\n' > "$manifest"
jobs_file=$OUT/jobs.txt
: > "$jobs_file"
first_seed=${SEEDS%% *}
while read -r scene w h photons exposure budgets; do
  for b in ${budgets//,/ }; do
    budget=$(awk -v b="$b" -v s="$TIME_SCALE" 'BEGIN { v = b * s; f = (v == int(v)) ? "%d" : "%g"; printf f, v }')
    for method in $METHODS; do
      for seed in $SEEDS; do
        dump=0; [ "$seed" = "$first_seed" ] && dump=1
        dir=$OUT/runs/${scene}_${budget}s_${method}_s${seed}
        printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$scene" "$budget" "$method" "$seed" "$w" "$h" "$photons" \
          "$exposure" "${REF[$scene]}" "$dir" >> "$manifest"
        in_list "$scene" "$RUN_SCENES" && in_list "$method" "$RUN_METHODS" && in_list "$seed" "$RUN_SEEDS" &&
          echo "$dir scenes/$scene.gltf ${REF[$scene]} $w $h $photons $exposure $budget $method $seed $dump" >> "$jobs_file"
      done
    done
  done
done <<<"$SCENES"

read -r n_todo todo_seconds < <(pending_seconds < "$jobs_file")
echo "== $(wc -l < "$jobs_file") runs (seeds $RUN_SEEDS; methods $RUN_METHODS; scenes $RUN_SCENES), $n_todo still to do: $(machine_time "$todo_seconds")"
run_jobs < "$jobs_file"
rm -f "$jobs_file"
runs_seconds=$(( $(date +%s) - wall_start ))

# 3. Tables, plots, figures.
echo "== tables"
bash "$here/summarize.sh" "$OUT"
echo "== plots"
bash "$here/make_plots.sh" "$OUT"
echo "== figures"
bash "$here/make_figures.sh" "$OUT"

wall=$(( $(date +%s) - wall_start ))
{
  echo "# Run information ($variant)"
  echo
  echo "- command: \`tests/experiments/run_experiments.sh $variant\` (JOBS=$JOBS, SEEDS=\"$SEEDS\", TIME_SCALE=$TIME_SCALE)"
  first_stats=$(tail -n +2 "$manifest" | head -n 1 | cut -f10)/stats.json
  echo "- photonshoot $(awk -F'"' '$2 == "version" { print $4; exit }' "$first_stats"), binary \`$BIN\` of $(date -u -r "$BIN" '+%Y-%m-%d %H:%M UTC'); the checkout at commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD -- src 2>/dev/null || echo ' (src/ modified)') (the binary's source only if it was built from it)"
  echo "- machine: $(nproc) cores, $(uname -m); runs in parallel: $JOBS (each single-threaded)"
  echo "- wall clock: $wall s in all, of which $runs_seconds s for the references and runs"
  echo "- methods: $METHODS; seeds: $SEEDS"
  echo
  echo "| scene | resolution | photons per pass | budgets (s) | reference |"
  echo "|---|---|---|---|---|"
  while read -r scene w h photons exposure budgets; do
    ref=${REF[$scene]}
    rtxt=${ref%.exr}.txt
    echo "| $scene | ${w}x${h} | $photons | ${budgets//,/, } (x $TIME_SCALE) | \`$ref\`: $(txt_value "$rtxt" method), $(awk '$1 == "spp:" { print $2 " spp" } $1 == "budget_seconds:" { print $2 " s" }' "$rtxt" 2>/dev/null), noise ~$(txt_value "$rtxt" noise_estimate_rmse) |"
  done <<<"$SCENES"
} > "$OUT/run_info.md"
echo "== done in $wall s: $OUT"
