#!/usr/bin/env bash
# ctest ExperimentTables: the table logic of summarize.sh (equal_time.md,
# with the path tracer's rows) and of sweep_summary.sh (each method's best
# setting and its neighbours in the grid) on made-up runs whose answers are
# known by hand: no renderer.
#
#   tests/experiments/summary_check.sh
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect() {  # file, fixed string that must be in it, what it shows
  grep -qF -- "$2" "$1" || { echo "summary_check.sh: $3: '$2' not in $(basename "$1"):" >&2; cat "$1" >&2; fail=1; }
}
refuse() {
  ! grep -qF -- "$2" "$1" || { echo "summary_check.sh: $3: '$2' in $(basename "$1")" >&2; fail=1; }
}

# A run: DIR, then its convergence rows (iteration,photon_paths,seconds,rmse,relmse
# each), then "final" and its final.csv row, or "-" for none, or "unfinished".
make_run() {
  local dir=$1; shift
  mkdir -p "$dir"
  echo "iteration,photon_paths,render_seconds,rmse,relmse" > "$dir/render.convergence.csv"
  while [ "$1" != final ]; do echo "$1" >> "$dir/render.convergence.csv"; shift; done
  printf '{\n  "counters": {\n    "iterations": 5,\n    "photon_paths": 500\n  }\n}\n' > "$dir/stats.json"
  case "$2" in
    unfinished) return 0 ;;
    -) echo "iteration,photon_paths,render_seconds,rmse,relmse" > "$dir/final.csv" ;;
    *) printf 'iteration,photon_paths,render_seconds,rmse,relmse\n%s\n' "$2" > "$dir/final.csv" ;;
  esac
  echo "photonshoot render (made up)" > "$dir/command.txt"
}

# 1. summarize.sh: the last row of each seed is the image at the budget,
#    the checkpoint before it lower on purpose (the last row counts, not
#    the least). ups: 0.5 and 0.7, mean 0.6; pt (its CSV ends at its last
#    round, no final row): 0.3 and 0.42, mean 0.36, 0.60 of UPS's; rapt
#    unfinished (no final.csv) and stale (no command.txt): left out.
d=$tmp/main
r=$d/runs
make_run "$r/ups1" "1,100,1.0,0.05,0.01" final "5,500,10.000000,0.5,0.2"
make_run "$r/ups2" "1,100,1.0,0.05,0.01" final "5,500,10.000000,0.7,0.3"
make_run "$r/pt1" "1,0,0.1,0.05,0.01" "64,0,10.0,0.3,0.1" final -
make_run "$r/pt2" "1,0,0.1,0.05,0.01" "60,0,10.0,0.42,0.1" final -
make_run "$r/rapt1" "1,100,1.0,0.05,0.01" final unfinished
make_run "$r/rapt2" "1,100,1.0,0.05,0.01" final "5,500,10.000000,0.1,0.1"
rm "$r/rapt2/command.txt"  # a run of the script before command.txt: stale
{
  printf 'scene\tbudget_seconds\tmethod\tseed\twidth\theight\tphotons\texposure\treference\tdir\n'
  for run in ups1 ups2 pt1 pt2 rapt1 rapt2; do
    m=${run%?}; s=${run#"$m"}
    printf 'door\t10\t%s\t%s\t8\t8\t100\t-1\tref.exr\t%s\n' "$m" "$s" "$r/$run"
  done
} > "$d/manifest.tsv"
bash "$here/summarize.sh" "$d" > /dev/null 2> "$tmp/main.err"
expect "$d/equal_time.md" "| door | 10 | ups | 2 | 10.0 | 0.6 (0.5-0.7) |" "UPS mean over its seeds' last rows"
expect "$d/equal_time.md" "| door | 10 | pt | 2 | 10.0 | 0.36 (0.3-0.42) | 0.1 (0.1-0.1) | 0.60 | - |" "the pt row, 0.60 of UPS"
refuse "$d/equal_time.md" "| rapt |" "an unfinished or stale run"
refuse "$d/table1.md" "| pt |" "pt in Table 1 (no photons)"
expect "$tmp/main.err" "2 runs of" "the count of unfinished runs"

# 2. sweep_summary.sh, 2 seeds. ups: default (1x, 4 fp) 0.5, 0.7 -> 0.6;
#    4x, 2 fp 0.3, 0.5 -> 0.4, its best; 1x, 1 fp 0.2, 0.9 -> 0.55 (the
#    least single run, not the best mean); 0.25x, 1 fp 0.1 with seed 2
#    unfinished (never best). ours-mh: 0.25x, 2 fp 0.35, 0.37 -> 0.36, the
#    winner; default 0.5, 0.5. pt: 0.8, 1.0 -> 0.9, 2.50 of the winner.
d=$tmp/sweep
r=$d/sweep/runs
mkdir -p "$r"
printf 'scene\tbudget_seconds\tmethod\tseed\twidth\theight\tphotons\texposure\treference\tdir\tphoton_factor\tfootprints\tradius\n' > "$d/sweep/manifest.tsv"
sweep_run() {  # method factor footprints seed rmse|unfinished
  local dir=$r/$1_p$2_r$3_s$4 n=$((100 * 4)) radius=0.${3}
  [ "$1" = pt ] && { n=0; radius=-; }
  if [ "$5" = unfinished ]; then make_run "$dir" "1,100,1.0,0.01,0.01" final unfinished
  else make_run "$dir" "1,100,1.0,0.01,0.01" final "7,700,5.000000,$5,0.5"; fi
  printf 'door\t5\t%s\t%s\t8\t8\t%s\t-1\tref.exr\t%s\t%s\t%s\t%s\n' "$1" "$4" "$n" "$dir" "$2" "$3" "$radius" >> "$d/sweep/manifest.tsv"
}
sweep_run ups 1 4 1 0.5; sweep_run ups 1 4 2 0.7
sweep_run ups 4 2 1 0.3; sweep_run ups 4 2 2 0.5
sweep_run ups 1 1 1 0.2; sweep_run ups 1 1 2 0.9
sweep_run ups 0.25 1 1 0.1; sweep_run ups 0.25 1 2 unfinished
sweep_run ours-mh 0.25 2 1 0.35; sweep_run ours-mh 0.25 2 2 0.37
sweep_run ours-mh 1 4 1 0.5; sweep_run ours-mh 1 4 2 0.5
sweep_run pt 1 - 1 0.8; sweep_run pt 1 - 2 1.0
bash "$here/sweep_summary.sh" "$d" > /dev/null 2> "$tmp/sweep.err"
b=$d/sweep_best.md
expect "$b" "| ups | 4x, 2 fp | 400 | 0.2 | 2 | 0.4 (0.3-0.5) | 0.6 | 0.67 | 1.11 |" "UPS's best: the lowest mean with every seed"
expect "$b" "| ours-mh | 0.25x, 2 fp | 400 | 0.2 | 2 | 0.36 (0.35-0.37) | 0.5 | 0.72 | 1.00 |" "ours-mh's best"
expect "$b" "| pt | - | 0 | - | 2 | 0.9 (0.8-1) | - | - | 2.50 firm |" "the pt row, firm: its every seed above the winner's"
expect "$b" "Winner, each method at its best: **ours-mh** (RMSE 0.36, 0.35-0.37 over seeds)." "the winner"
expect "$b" "0.1 (1 of 2 seeds)" "a setting short of seeds, shown as such"
[ "$(tail -n +2 "$d/sweep.csv" | wc -l)" = 13 ] || { echo "summary_check.sh: sweep.csv should have 13 finished runs" >&2; fail=1; }
expect "$d/sweep.csv" "door,5,ups,4,400,2,0.2,1,7,5.000000,0.3,0.5" "a sweep.csv row: the run's last row"
# 3. sweep_summary.sh, the neighbours of each best cell (issue 27). rapt on
#    a 3 x 3 grid (factors 1, 4, 16; footprints 1, 2, 4), best at 4x, 2 fp
#    (0.40, 0.42 -> 0.41): fewer photons 0.61 (1.49x, firm), more 0.5
#    (1.22x, firm), smaller R_0 0.7 (1.71x, firm), larger R_0 0.41, 0.5 ->
#    0.455 (1.11x, its 0.41 below the best's 0.42: not firm): inside. ups
#    wins at 16x, 2 fp (0.3, 0.3), the largest factor, its other sides not
#    run: open, and the cells that would close it are named.
d=$tmp/grid
r=$d/sweep/runs
mkdir -p "$r"
printf 'scene\tbudget_seconds\tmethod\tseed\twidth\theight\tphotons\texposure\treference\tdir\tphoton_factor\tfootprints\tradius\n' > "$d/sweep/manifest.tsv"
grid() {  # method factor footprints rmse_seed1 rmse_seed2
  sweep_run "$1" "$2" "$3" 1 "$4"; sweep_run "$1" "$2" "$3" 2 "$5"
}
grid rapt 1 1 0.9 0.9; grid rapt 1 2 0.6 0.62; grid rapt 1 4 0.8 0.8
grid rapt 4 1 0.7 0.7; grid rapt 4 2 0.4 0.42; grid rapt 4 4 0.41 0.5
grid rapt 16 1 0.9 0.9; grid rapt 16 2 0.5 0.5; grid rapt 16 4 0.9 0.9
grid ups 16 2 0.3 0.3; grid ups 4 2 0.5 0.5
bash "$here/sweep_summary.sh" "$d" > /dev/null 2> "$tmp/grid.err"
b=$d/sweep_best.md
expect "$b" "| rapt | 4x, 2 fp | 400 | 0.2 | 2 | 0.41 (0.4-0.42) | 0.8 | 0.51 | 1.37 firm | photons -: 1.49x firm; photons +: 1.22x firm; R_0 -: 1.71x firm; R_0 +: 1.11x | inside |" "an optimum inside the grid, each neighbour's ratio and firmness"
expect "$b" "| ups | 16x, 2 fp | 400 | 0.2 | 2 | 0.3 (0.3-0.3) | - | - | 1.00 | photons -: 1.67x firm; photons +: edge; R_0 -: not run; R_0 +: not run | open |" "an optimum on the grid's edge"
# shellcheck disable=SC2016  # the backquotes are markdown, not a command
expect "$b" '`SCENES=door METHODS=ups PHOTON_FACTORS=64 FOOTPRINTS=2 BUDGET=5`' "the cell beyond the edge"
# shellcheck disable=SC2016
expect "$b" '`SCENES=door METHODS=ups PHOTON_FACTORS=16 FOOTPRINTS=1 BUDGET=5`' "a cell not run"
refuse "$b" "METHODS=rapt PHOTON_FACTORS" "no cell to run for an optimum inside"
expect "$d/sweep_best.csv" "door,5,rapt,4,2,400,0.2,2,0.41,0.4,0.42,1" "sweep_best.csv: rapt closed"
expect "$d/sweep_best.csv" "door,5,ups,16,2,400,0.2,2,0.3,0.3,0.3,0" "sweep_best.csv: ups open"

[ "$fail" = 0 ] && echo "summary_check.sh: summarize.sh and sweep_summary.sh give the answers known by hand"
exit "$fail"
