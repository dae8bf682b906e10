#!/usr/bin/env bash
# The tables of the settings sweep (sweep.sh calls it; it can be rerun
# alone on finished runs):
#
#   tests/experiments/sweep_summary.sh notes/results/<variant>
#
# Reads DIR/sweep/manifest.tsv and each finished run's (final.csv and
# command.txt, runs_lib.sh) render.convergence.csv
# and final.csv; writes
#   DIR/sweep.csv      one row per finished run, its image at the budget:
#                      scene,budget_seconds,method,photon_factor,photons,
#                      footprints,radius,seed,iterations,render_seconds,rmse,relmse
#                      (pt: photons 0, footprints and radius -)
#   DIR/sweep_best.md  per scene and budget, each method's best setting (the
#                      lowest mean RMSE over seeds, among the settings with
#                      every seed the method has anywhere), its RMSE (min-max),
#                      its RMSE at the default setting (1x photons, 4
#                      footprints) and against the best of all methods, and
#                      whether it is firm (beyond the seeds' spread); its four
#                      neighbours in the grid (fewer and more photons per
#                      pass, smaller and larger R_0): each one's mean RMSE over
#                      the best's, "firm" when its every seed is above the
#                      best's every seed, "edge" when the grid has no cell on
#                      that side, "not run" when the method lacks it (or some
#                      of its seeds); the commands that would run the missing
#                      sides; the winner; then the mean RMSE of every setting.
#   DIR/sweep_best.csv the same, one row per scene, budget and method:
#                      scene,budget_seconds,method,photon_factor,footprints,
#                      photons,radius,seeds,rmse,rmse_min,rmse_max,closed
#                      (closed: 1 when all four neighbours are worse)
set -euo pipefail
dir=${1:?usage: sweep_summary.sh notes/results/<variant>}
manifest=$dir/sweep/manifest.tsv
[ -f "$manifest" ] || { echo "sweep_summary.sh: $manifest not found (run sweep.sh first)" >&2; exit 1; }
csv=$dir/sweep.csv
echo "scene,budget_seconds,method,photon_factor,photons,footprints,radius,seed,iterations,render_seconds,rmse,relmse" > "$csv.tmp"
left=0
while IFS=$'\t' read -r scene budget method seed _w _h photons _exposure _ref run pf fp radius; do
  if [ ! -f "$run/final.csv" ] || [ ! -f "$run/command.txt" ]; then left=$((left + 1)); continue; fi  # finished: runs_lib.sh
  # The last row by iteration: the final.csv row when there is one.
  last=$( { tail -n +2 "$run/render.convergence.csv"; tail -n +2 "$run/final.csv"; } | sort -t, -k1,1n | tail -n 1)
  IFS=, read -r it _paths secs rmse relmse <<<"$last"
  echo "$scene,$budget,$method,$pf,$photons,$fp,$radius,$seed,$it,$secs,$rmse,$relmse" >> "$csv.tmp"
done < <(tail -n +2 "$manifest")
mv "$csv.tmp" "$csv"
[ "$left" = 0 ] || echo "sweep_summary.sh: $left runs of $manifest unfinished (no final.csv or command.txt), left out" >&2

awk -F, -v best_csv="$dir/sweep_best.csv" '
function setting(pf, fp) { return (fp == "-") ? "-" : pf "x, " fp " fp" }
# The neighbour of the best cell bk of (g, m) at factor index ia, footprint
# index ib: its mean over the best mean and whether it is worse beyond the
# spread, or why there is none. Sets open_side when it is not worse.
function side(g, m, bk, ia, ib, label,    k) {
  if (ia < 1 || ia > npf || ib < 1 || ib > nfp) { open_side = 1; return label " edge" }
  k = g SUBSEP m SUBSEP pfl[ia] SUBSEP fpl[ib]
  if (!(k in n) || n[k] < nseeds[g, m]) { open_side = 1; return label " not run" }
  if (s[k] / n[k] <= s[bk] / n[bk]) open_side = 1
  return sprintf("%s %.2fx%s", label, (s[k] / n[k]) / (s[bk] / n[bk]), (n[k] > 1 && n[bk] > 1 && lo[k] > hi[bk]) ? " firm" : "")
}
# The sweep.sh variables that run the side of the best cell at (ia, ib), as
# factor and footprint values beyond the grid when it has none there.
function cmd(g, m, ia, ib, dpf, dfp,    pf, fp, k, sc) {
  split(g, sc, SUBSEP)
  pf = (ia < 1) ? pfl[1] / 4 : (ia > npf) ? pfl[npf] * 4 : pfl[ia]
  fp = (ib < 1) ? fpl[1] / 2 : (ib > nfp) ? fpl[nfp] * 2 : fpl[ib]
  if (ia >= 1 && ia <= npf && ib >= 1 && ib <= nfp) { k = g SUBSEP m SUBSEP pfl[ia] SUBSEP fpl[ib]; if ((k in n) && n[k] >= nseeds[g, m]) return "" }
  return sprintf("SCENES=%s METHODS=%s PHOTON_FACTORS=%g FOOTPRINTS=%g BUDGET=%s", sc[1], m, pf, fp, sc[2])
}
function index_of(list, nl, x,    i) { for (i = 1; i <= nl; i++) if (list[i] == x) return i; return 0 }
NR == 1 { next }
{
  g = $1 SUBSEP $2; m = $3; k = g SUBSEP m SUBSEP $4 SUBSEP $6
  if (!(g in gseen)) { gseen[g] = 1; groups[++ng] = g }
  if (!((g, m) in mseen)) { mseen[g, m] = 1 }
  if (!(k in n)) { nk[g, m]++; keys[g, m, nk[g, m]] = k; pfk[k] = $4; fpk[k] = $6; phk[k] = $5; rk[k] = $7
    if ($6 != "-" && !(($4) in pfseen)) { pfseen[$4] = 1; pfl[++npf] = $4 }
    if ($6 != "-" && !(($6) in fpseen)) { fpseen[$6] = 1; fpl[++nfp] = $6 } }
  n[k]++; s[k] += $11
  if (!(k in lo) || $11 + 0 < lo[k]) lo[k] = $11 + 0; if (!(k in hi) || $11 + 0 > hi[k]) hi[k] = $11 + 0
  if (!((g, m, $8) in seedseen)) { seedseen[g, m, $8] = 1; nseeds[g, m]++ }
}
END {
  nm = split("ups rapt rapt-paper ours-paper ours-mh pt", order, " ")
  scene_rank["door"] = 1; scene_rank["darkroom"] = 2
  for (i = 1; i <= ng; i++) for (j = i + 1; j <= ng; j++) {
    split(groups[i], a, SUBSEP); split(groups[j], b, SUBSEP)
    if (scene_rank[b[1]] < scene_rank[a[1]] || (b[1] == a[1] && b[2] + 0 < a[2] + 0)) { t = groups[i]; groups[i] = groups[j]; groups[j] = t }
  }
  for (i = 1; i <= npf; i++) for (j = i + 1; j <= npf; j++) if (pfl[j] + 0 < pfl[i] + 0) { t = pfl[i]; pfl[i] = pfl[j]; pfl[j] = t }
  for (i = 1; i <= nfp; i++) for (j = i + 1; j <= nfp; j++) if (fpl[j] + 0 < fpl[i] + 0) { t = fpl[i]; fpl[i] = fpl[j]; fpl[j] = t }
  fps = ""; for (i = 1; i <= nfp; i++) fps = fps (i > 1 ? ", " : "") fpl[i]
  print "scene,budget_seconds,method,photon_factor,footprints,photons,radius,seeds,rmse,rmse_min,rmse_max,closed" > best_csv
  print "# Each method at its best setting"
  print ""
  print "The settings sweep (tests/experiments/sweep.sh): photons per pass at multiples of the"
  print "variant'\''s setting, R_0 at " fps " pixel footprints (\"fp\"; 4 is the default), r_vis = R_0;"
  print "the path tracer at its one setting. RMSE of the image at the budget against the"
  print "reference, mean over seeds (min-max). A setting competes only with every seed the"
  print "method has; \"best\" is its lowest mean RMSE, \"default\" the 1x, 4 fp setting, \"vs winner\""
  print "the best over the best of all methods, \"firm\" when the method'\''s every seed is above the"
  print "winner'\''s every seed (two seeds at least). Neighbours: the best cell'\''s four neighbours in the grid (photons"
  print "per pass one step fewer and more, R_0 one step smaller and larger), each one'\''s mean RMSE"
  print "over the best'\''s, \"firm\" beyond the seeds'\'' spread; \"edge\": the grid ends there, \"not"
  print "run\": the method lacks that cell. \"inside\": all four neighbours are worse."
  for (gi = 1; gi <= ng; gi++) {
    g = groups[gi]; split(g, p, SUBSEP)
    win = ""; winr = -1
    for (mi = 1; mi <= nm; mi++) {
      m = order[mi]; if (!((g, m) in mseen)) continue
      bestk = ""
      for (q = 1; q <= nk[g, m]; q++) {
        k = keys[g, m, q]
        if (n[k] < nseeds[g, m]) continue
        if (bestk == "" || s[k] / n[k] < s[bestk] / n[bestk]) bestk = k
      }
      best[g, m] = bestk
      if (bestk != "" && (winr < 0 || s[bestk] / n[bestk] < winr)) { winr = s[bestk] / n[bestk]; win = m; wink = bestk }
    }
    printf "\n## %s, %s s each\n\n", p[1], p[2]
    print "| method | best setting | photons per pass | R_0 (m) | seeds | RMSE | RMSE at default | best vs default | vs winner | neighbours | optimum |"
    print "|---|---|---|---|---|---|---|---|---|---|---|"
    ncmd = 0
    for (mi = 1; mi <= nm; mi++) {
      m = order[mi]; if (!((g, m) in mseen)) continue
      k = best[g, m]
      if (k == "") { printf "| %s | no setting with all %d seeds | | | | | | | | | |\n", m, nseeds[g, m]; continue }
      kd = g SUBSEP m SUBSEP "1" SUBSEP "4"
      dflt = (kd in n && n[kd] == nseeds[g, m]) ? sprintf("%.4g", s[kd] / n[kd]) : "-"
      ratio = (dflt != "-" && s[kd] > 0) ? sprintf("%.2f", (s[k] / n[k]) / (s[kd] / n[kd])) : "-"
      vsw = (winr > 0) ? sprintf("%.2f%s", (s[k] / n[k]) / winr, (m != win && n[k] > 1 && n[wink] > 1 && lo[k] > hi[wink]) ? " firm" : "") : "-"
      if (fpk[k] == "-") { nb = "-"; opt = "-"; closed = "-" }
      else {
        ia = index_of(pfl, npf, pfk[k]); ib = index_of(fpl, nfp, fpk[k]); open_side = 0
        nb = side(g, m, k, ia - 1, ib, "photons -:") "; " side(g, m, k, ia + 1, ib, "photons +:") "; " side(g, m, k, ia, ib - 1, "R_0 -:") "; " side(g, m, k, ia, ib + 1, "R_0 +:")
        opt = open_side ? "open" : "inside"; closed = open_side ? 0 : 1
        if (open_side) {
          c = cmd(g, m, ia - 1, ib); if (c != "") cmds[++ncmd] = c
          c = cmd(g, m, ia + 1, ib); if (c != "") cmds[++ncmd] = c
          c = cmd(g, m, ia, ib - 1); if (c != "") cmds[++ncmd] = c
          c = cmd(g, m, ia, ib + 1); if (c != "") cmds[++ncmd] = c
        }
      }
      printf "| %s | %s | %s | %s | %d | %.4g (%.4g-%.4g) | %s | %s | %s | %s | %s |\n", m, setting(pfk[k], fpk[k]), phk[k], rk[k], n[k], s[k] / n[k], lo[k], hi[k], dflt, ratio, vsw, nb, opt
      printf "%s,%s,%s,%s,%s,%s,%s,%d,%.6g,%.6g,%.6g,%s\n", p[1], p[2], m, pfk[k], fpk[k], phk[k], rk[k], n[k], s[k] / n[k], lo[k], hi[k], closed > best_csv
    }
    if (win != "") printf "\nWinner, each method at its best: **%s** (RMSE %.4g, %.4g-%.4g over seeds).\n", win, winr, lo[wink], hi[wink]
    if (ncmd > 0) {
      print "\nNot every optimum is inside the grid. The cells that would close them (sweep.sh variables):\n"
      for (c = 1; c <= ncmd; c++) if (!(cmds[c] in cseen)) { cseen[cmds[c]] = 1; printf "- `%s`\n", cmds[c] }
    }
    printf "\nMean RMSE of every setting (photons factor x, R_0 in footprints):\n\n| method |"
    for (ia = 1; ia <= npf; ia++) for (ib = 1; ib <= nfp; ib++) printf " %sx, %s fp |", pfl[ia], fpl[ib]
    printf "\n|---|"; for (ia = 1; ia <= npf * nfp; ia++) printf "---|"; print ""
    for (mi = 1; mi <= nm; mi++) {
      m = order[mi]; if (!((g, m) in mseen) || m == "pt") continue
      printf "| %s |", m
      for (ia = 1; ia <= npf; ia++) for (ib = 1; ib <= nfp; ib++) {
        k = g SUBSEP m SUBSEP pfl[ia] SUBSEP fpl[ib]
        if (!(k in n)) printf " - |"; else printf " %.4g%s |", s[k] / n[k], (n[k] < nseeds[g, m]) ? sprintf(" (%d of %d seeds)", n[k], nseeds[g, m]) : ""
      }
      print ""
    }
  }
}' "$csv" > "$dir/sweep_best.md"
echo "sweep_summary.sh: wrote $csv ($(( $(wc -l < "$csv") - 1 )) runs), $dir/sweep_best.md and $dir/sweep_best.csv"
