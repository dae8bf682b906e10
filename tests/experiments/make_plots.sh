#!/usr/bin/env bash
# The error-against-time plots of one experiment run (after summarize.sh):
#
#   tests/experiments/make_plots.sh notes/results/<variant>
#
# For every scene and budget: DIR/plots/<scene>_<budget>s_rmse.png and
# _relmse.png (rmse_vs_time.gnuplot), one curve per method with the seeds'
# spread.
set -euo pipefail
dir=${1:?usage: make_plots.sh notes/results/<variant>}
here=$(cd "$(dirname "$0")" && pwd)
command -v gnuplot >/dev/null || { echo "make_plots.sh: gnuplot not found (Debian package gnuplot-nox; make experiments installs it)" >&2; exit 1; }
methods="ups rapt rapt-paper ours-paper ours-mh pt"
colours="#7f7f7f #1f77b4 #9467bd #d62728 #2ca02c #ff7f0e"
txt_value() { awk -v k="$2:" '$1 == k { print $2; exit }' "$1" 2>/dev/null; }

tail -n +2 "$dir/manifest.tsv" | cut -f1,2,9 | sort -u | while IFS=$'\t' read -r scene budget ref; do
  files="" labels="" cols="" i=0
  for m in $methods; do
    i=$((i + 1))
    f=$dir/plots/data/${scene}_${budget}_$m.dat
    [ -f "$f" ] || continue
    files="$files $f"; labels="$labels $m"; cols="$cols $(echo "$colours" | cut -d' ' -f$i)"
  done
  [ -n "$files" ] || continue
  noise=$(txt_value "${ref%.exr}.txt" noise_estimate_rmse); noise=${noise:-0}
  res=$(awk -F'\t' -v s="$scene" '$1 == s { print $5 "x" $6 ", " $7 " photons per pass"; exit }' "$dir/manifest.tsv")
  for metric in rmse relmse; do
    out=$dir/plots/${scene}_${budget}s_$metric.png
    gnuplot -e "files='${files# }'; labels='${labels# }'; colours='${cols# }'; metric='$metric'; refnoise=$noise; out='$out'; title='$scene, $res, budget $budget s: mean over seeds, band = min-max'" \
      "$here/rmse_vs_time.gnuplot"
    echo "make_plots.sh: wrote $out"
  done
done
