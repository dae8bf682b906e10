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
# F invariant, f running; notes/equations.md, "Replica exchange").
#
# Variants:
#   quick  80x60 (Cornell 64x64), a tenth of the paper's photons per pass,
#          budgets Door 2 s and 8 s, Dark Room 8 s, Cornell 4 s, seeds 1 2.
#          References: scenes/reference_<scene>.exr when it has this
#          resolution, else a quick one rendered here (make_references.sh
#          --profile quick, ~2 min). Expected: about 4 min on 2 cores.
#   scaled the full experiment with a sixteenth of its pixels, of its photons
#          per pass and of its budgets: 160x120 (Cornell 128x128), 12.5K /
#          6.25K / 3.125K photons per pass, budgets Door 37.5 s and 225 s,
#          Dark Room 225 s, Cornell 112.5 s, seeds 1 2 3. Every stage costs
#          in proportion to pixels or photons, so each run does about as many
#          iterations, with as many photons per pixel, as the full run would:
#          the same regime in a sixteenth of the time (notes/results.md says
#          where this holds). Needs scenes/reference-scaled/ (make
#          references-scaled, ~32 min). 5 methods x 3 seeds x 600 s = 2.5 h of
#          runs: about 80 min wall clock with JOBS=2. Resumes like full.
#   full   the paper's settings: 640x480 (Cornell 512x512, Table 1) with
#          200K / 100K / 50K photons per pass, budgets Door 10 and 60 min,
#          Dark Room 60 min, Cornell 30 min, seeds 1 2 3; needs
#          scenes/reference_<scene>.exr (make references). 5 methods x 3
#          seeds x 160 min = 40 h of runs: about 20 h wall clock with JOBS=2.
#          Runs already finished (their final.csv exists) are kept, so an
#          interrupted full run resumes; delete notes/results/full/runs to
#          start over.
#
# Environment: JOBS (runs at once, default 2; each run is single-threaded),
# RESULTS_DIR (instead of notes/results/<variant>), REF_DIR (instead of
# scenes/, or scenes/reference-scaled/ for scaled: where the references are
# looked for),
# SEEDS (e.g. "1 2 3 4 5"), TIME_SCALE (multiplies every budget; 0.25 gives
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

variant=${1:-}
case "$variant" in
  quick|scaled|full) ;;
  *) echo "usage: $0 quick|scaled|full" >&2; exit 2 ;;
esac
BIN=${PHOTONSHOOT:-build/photonshoot}
[ -x "$BIN" ] || { echo "run_experiments.sh: $BIN not found; build first (make build)" >&2; exit 1; }
JOBS=${JOBS:-2}
TIME_SCALE=${TIME_SCALE:-1}
OUT=${RESULTS_DIR:-notes/results/$variant}
if [ "$variant" = scaled ]; then REF_DIR=${REF_DIR:-scenes/reference-scaled}; else REF_DIR=${REF_DIR:-scenes}; fi
METHODS="ups rapt rapt-paper ours-paper ours-mh"

# scene width height photons exposure budgets (seconds, before TIME_SCALE)
if [ "$variant" = quick ]; then
  SEEDS=${SEEDS:-1 2}
  SCENES="door 80 60 20000 -1 2,8
darkroom 80 60 10000 -1 8
cornell 64 64 5000 0 4"
elif [ "$variant" = scaled ]; then
  SEEDS=${SEEDS:-1 2 3}
  SCENES="door 160 120 12500 -1 37.5,225
darkroom 160 120 6250 -1 225
cornell 128 128 3125 0 112.5"
else
  SEEDS=${SEEDS:-1 2 3}
  SCENES="door 640 480 200000 -1 600,3600
darkroom 640 480 100000 -1 3600
cornell 512 512 50000 0 1800"
fi

method_flags() {
  case "$1" in
    ups) echo "--method ups" ;;
    rapt) echo "--method rapt" ;;
    rapt-paper) echo "--method rapt --paper" ;;
    ours-paper) echo "--method ours --paper" ;;
    ours-mh) echo "--method ours" ;;
  esac
}

txt_value() { awk -v k="$2:" '$1 == k { print $2; exit }' "$1" 2>/dev/null; }
json_number() { awk -v k="\"$2\":" '$1 == k && $2 !~ /^"/ { v = $2; sub(/,$/, "", v); print v; exit }' "$1"; }  # numbers only: the parameters block holds the same names as text

wall_start=$(date +%s)
mkdir -p "$OUT"
[ "$variant" = quick ] && rm -rf "$OUT/runs"
mkdir -p "$OUT/runs" "$OUT/references"

# 1. References: REF_DIR's (the committed ones in scenes/) when the
#    resolution matches, else (quick only) one rendered here.
echo "== references"
declare -A REF
need_quick=()
while read -r scene w h _; do
  txt=$REF_DIR/reference_$scene.txt
  if [ -f "$REF_DIR/reference_$scene.exr" ] && [ "$(txt_value "$txt" width)" = "$w" ] && [ "$(txt_value "$txt" height)" = "$h" ]; then
    REF[$scene]=$REF_DIR/reference_$scene.exr
  elif [ "$variant" = quick ]; then
    REF[$scene]=$OUT/references/reference_$scene.exr
    { [ -f "${REF[$scene]}" ] && [ "$(txt_value "$OUT/references/reference_$scene.txt" width)" = "$w" ] &&
      [ "$(txt_value "$OUT/references/reference_$scene.txt" height)" = "$h" ]; } || need_quick+=("$scene")
  else
    echo "run_experiments.sh: $REF_DIR/reference_$scene.exr at ${w}x${h} is missing; run 'make references$( [ "$variant" = scaled ] && echo -scaled)' first" >&2
    exit 1
  fi
done <<<"$SCENES"
if [ ${#need_quick[@]} -gt 0 ]; then
  bash "$here/make_references.sh" --profile quick --out-dir "$OUT/references" --jobs "$JOBS" "${need_quick[@]}"
fi
for scene in door darkroom cornell; do echo "  $scene: ${REF[$scene]}"; done

# 2. The runs, JOBS at a time. The first seed of each (scene, budget,
#    method) also dumps its maps and photon distribution (Fig. 2, 3 (c)).
run_one() {
  local scene=$1 w=$2 h=$3 photons=$4 exposure=$5 budget=$6 method=$7 seed=$8 dump=$9
  local dir=$OUT/runs/${scene}_${budget}s_${method}_s${seed}
  local ref=${REF[$scene]} extra=() t0 rmse relmse iters paths secs last
  if [ -f "$dir/final.csv" ]; then echo "  kept   $dir"; return 0; fi
  rm -rf "$dir"; mkdir -p "$dir"
  [ "$dump" = 1 ] && extra=(--dump "$dir/dump")
  t0=$(date +%s)
  # shellcheck disable=SC2046  # method_flags is a list of words on purpose
  "$BIN" render "scenes/$scene.gltf" $(method_flags "$method") --width "$w" --height "$h" --photons "$photons" \
    --iterations 0 --seconds "$budget" --seed "$seed" --exposure "$exposure" --reference "$ref" \
    --stats "$dir/stats.json" --out "$dir/render.exr" --quiet "${extra[@]}" > "$dir/log.txt" 2>&1 ||
    { echo "run_experiments.sh: run failed: $dir (see $dir/log.txt)" >&2; return 1; }
  # The image at the budget: its error as one more row, if the last
  # iteration was not a checkpoint already. Its render seconds are the sum
  # of the phases (the convergence CSV's seconds also leave the checkpoint
  # evaluation out).
  read -r rmse relmse < <("$BIN" compare "$ref" "$dir/render.exr" | awk '$1 == "rmse:" { r = $2 } $1 == "relmse:" { m = $2 } END { print r, m }')
  iters=$(json_number "$dir/stats.json" iterations)
  paths=$(json_number "$dir/stats.json" photon_paths)
  secs=$(awk -F': ' '/"(eye_pass|kdtree|photon_pass|statistics|map)_seconds"/ { v = $2; sub(/,$/, "", v); s += v } END { printf "%.6f", s }' "$dir/stats.json")
  last=$(tail -n 1 "$dir/render.convergence.csv" | cut -d, -f1)
  {
    echo "iteration,photon_paths,render_seconds,rmse,relmse"
    [ "$last" = "$iters" ] || echo "$iters,$paths,$secs,$rmse,$relmse"
  } > "$dir/final.csv.tmp"
  mv "$dir/final.csv.tmp" "$dir/final.csv"
  [ "${KEEP_CHECKPOINTS:-0}" = 1 ] || rm -f "$dir"/render.iter*.exr
  rm -f "$dir/dump/hit_points.csv"  # 40 MB at 640x480; the pipeline does not use it
  echo "  done   $dir ($iters iterations, rmse $rmse, $(( $(date +%s) - t0 )) s)"
}

manifest=$OUT/manifest.tsv
printf 'scene\tbudget_seconds\tmethod\tseed\twidth\theight\tphotons\texposure\treference\tdir\n' > "$manifest"
jobs_list=()
first_seed=${SEEDS%% *}
while read -r scene w h photons exposure budgets; do
  for b in ${budgets//,/ }; do
    budget=$(awk -v b="$b" -v s="$TIME_SCALE" 'BEGIN { v = b * s; f = (v == int(v)) ? "%d" : "%g"; printf f, v }')
    for method in $METHODS; do
      for seed in $SEEDS; do
        dump=0; [ "$seed" = "$first_seed" ] && dump=1
        jobs_list+=("$scene $w $h $photons $exposure $budget $method $seed $dump")
        printf '%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n' "$scene" "$budget" "$method" "$seed" "$w" "$h" "$photons" \
          "$exposure" "${REF[$scene]}" "$OUT/runs/${scene}_${budget}s_${method}_s${seed}" >> "$manifest"
      done
    done
  done
done <<<"$SCENES"

total_cpu=$(for j in "${jobs_list[@]}"; do echo "$j"; done | awk '{ s += $6 } END { printf "%d", s }')
echo "== ${#jobs_list[@]} runs, $total_cpu s of budgets, $JOBS at a time (about $(( total_cpu / JOBS / 60 )) min)"
running=0 n=0 failed=0
for j in "${jobs_list[@]}"; do
  n=$((n + 1))
  read -r -a job <<<"$j"
  echo "  [$n/${#jobs_list[@]}] ${job[0]} ${job[5]}s ${job[6]} seed ${job[7]}"
  run_one "${job[@]}" &
  running=$((running + 1))
  if [ "$running" -ge "$JOBS" ]; then wait -n || failed=$((failed + 1)); running=$((running - 1)); fi
done
while [ "$running" -gt 0 ]; do wait -n || failed=$((failed + 1)); running=$((running - 1)); done
[ "$failed" = 0 ] || { echo "run_experiments.sh: $failed runs failed" >&2; exit 1; }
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
  echo "- photonshoot $(awk -F'"' '$2 == "version" { print $4; exit }' "$first_stats"), commit $(git rev-parse --short HEAD 2>/dev/null || echo unknown)$(git diff --quiet HEAD -- src 2>/dev/null || echo ' (src/ modified)')"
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
