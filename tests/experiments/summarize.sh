#!/usr/bin/env bash
# The tables of one experiment run (run_experiments.sh calls it; it can be
# rerun alone on finished runs):
#
#   tests/experiments/summarize.sh notes/results/<variant>
#
# Reads DIR/manifest.tsv and every run's render.convergence.csv, final.csv
# and stats.json; writes
#   DIR/errors.csv          every checkpoint of every run: scene,budget_seconds,
#                           method,seed,iteration,photon_paths,render_seconds,
#                           rmse,relmse,row (row: checkpoint, or final for the
#                           image at the budget when it was not a checkpoint)
#   DIR/shares.csv          every run's counters behind Table 1
#   DIR/table1.md           Table 1 as measured, both definitions of the
#                           visible share, the paper's numbers beside
#   DIR/equal_time.md       RMSE and relMSE at each budget, per method
#   DIR/time_to_rmse.md     time each method needs to reach given RMSE levels
#   DIR/cost.md             where each method's time goes: photon paths and
#                           new chain states per second of photon pass, the
#                           share of render time in photon passes, map time
#   DIR/plots/data/*.dat    the curves for the gnuplot scripts
# All numbers over seeds are the mean with the (min - max) spread.
set -euo pipefail
dir=${1:?usage: summarize.sh notes/results/<variant>}
manifest=$dir/manifest.tsv
[ -f "$manifest" ] || { echo "summarize.sh: $manifest not found (run run_experiments.sh first)" >&2; exit 1; }
mkdir -p "$dir/plots/data"

json_number() { awk -v k="\"$2\":" '$1 == k && $2 !~ /^"/ { v = $2; sub(/,$/, "", v); print v; found = 1; exit } END { if (!found) print "nan" }' "$1"; }

# errors.csv and shares.csv, one pass over the manifest.
errors=$dir/errors.csv
shares=$dir/shares.csv
echo "scene,budget_seconds,method,seed,iteration,photon_paths,render_seconds,rmse,relmse,row" > "$errors"
echo "scene,budget_seconds,method,seed,iterations,photon_paths,visible_share,chain_recorded_visible_share,chain_candidates_visible_share_rvis,uniform_pass_visible_share,chain_paths,map_seconds,render_seconds,uniform_pass_visible_share_rvis" > "$shares"
# A run is finished when it has final.csv and command.txt (runs_lib.sh;
# a run of a script before command.txt is stale, made again by the next run).
finished() { [ -f "$1/final.csv" ] && [ -f "$1/command.txt" ]; }
left_out=$(tail -n +2 "$manifest" | cut -f10 | while read -r run; do finished "$run" || echo "$run"; done)
[ -z "$left_out" ] || echo "summarize.sh: $(wc -l <<<"$left_out") runs of $manifest unfinished (no final.csv or command.txt), left out; the first: $(head -n 1 <<<"$left_out")" >&2
tail -n +2 "$manifest" | while IFS=$'\t' read -r scene budget method seed _w _h _photons _exposure _ref run; do
  finished "$run" || continue
  key="$scene,$budget,$method,$seed"
  tail -n +2 "$run/render.convergence.csv" | sed "s/^/$key,/; s/\$/,checkpoint/" >> "$errors"
  tail -n +2 "$run/final.csv" | sed "s/^/$key,/; s/\$/,final/" >> "$errors"
  s=$run/stats.json
  echo "$key,$(json_number "$s" iterations),$(json_number "$s" photon_paths),$(json_number "$s" visible_share),$(json_number "$s" chain_recorded_visible_share),$(json_number "$s" chain_candidates_visible_share_rvis),$(json_number "$s" uniform_pass_visible_share),$(json_number "$s" chain_paths),$(json_number "$s" map_seconds),$(json_number "$s" render_seconds),$(json_number "$s" uniform_pass_visible_share_rvis)" >> "$shares"
done

# Shared by the tables' awk programs: the scene and method orders, and each
# scene's budgets (add_budget as rows come; sort_budgets gives them in
# increasing order as budget_list[scene, 1..nbudgets[scene]]).
awk_common='
function add_budget(s, b) { if (!((s, b) in budget_seen)) { budget_seen[s, b] = 1; nbudgets[s]++; budget_list[s, nbudgets[s]] = b } }
function sort_budgets(s,   i, j, t) {
  for (i = 1; i <= nbudgets[s]; i++) for (j = i + 1; j <= nbudgets[s]; j++)
    if (budget_list[s, j] + 0 < budget_list[s, i] + 0) { t = budget_list[s, i]; budget_list[s, i] = budget_list[s, j]; budget_list[s, j] = t }
}
BEGIN { split("door darkroom cornell", scene_order, " "); nmethods = split("ups rapt rapt-paper ours-paper ours-mh pt", method_order, " ") }'

# Table 1. The paper's values by scene and budget rank (Door: 10 min, then
# 60 min; one budget for the others), from its Table 1.
awk -F, "$awk_common"'
function pct(x) { return sprintf("%.1f %%", 100 * x) }
function cell(k, c,   n) { n = cnt[k]; if (!n) return "-"; return sprintf("%s (%.1f-%.1f)", pct(sum[k, c] / n), 100 * lo[k, c], 100 * hi[k, c]) }
function add(k, c, v) { sum[k, c] += v; if (!((k, c) in lo) || v < lo[k, c]) lo[k, c] = v; if (!((k, c) in hi) || v > hi[k, c]) hi[k, c] = v }
BEGIN {
  paper["door", 1, "ups"] = "1.5 %";  paper["door", 1, "rapt"] = "36.4 %"; paper["door", 1, "ours"] = "43.7 %"
  paper["door", 2, "ups"] = "1.2 %";  paper["door", 2, "rapt"] = "30.5 %"; paper["door", 2, "ours"] = "41.6 %"
  paper["darkroom", 1, "ups"] = "23.6 %"; paper["darkroom", 1, "rapt"] = "61.9 %"; paper["darkroom", 1, "ours"] = "71.2 %"
  paper["cornell", 1, "ups"] = "72.1 %";  paper["cornell", 1, "rapt"] = "84.7 %"; paper["cornell", 1, "ours"] = "83.2 %"
  ptime["door", 1] = "10 min"; ptime["door", 2] = "60 min"; ptime["darkroom", 1] = "60 min"; ptime["cornell", 1] = "30 min"
}
NR == 1 { next }
{
  k = $1 SUBSEP $2 SUBSEP $3
  cnt[k]++; iters[k] += $5; paths[k] += $6
  add(k, "vis", $7); add(k, "chain", $8); add(k, "cand", $9); add(k, "uni", $10); add(k, "unirvis", $14)
  add_budget($1, $2)
}
END {
  print "# Table 1 as measured"
  print ""
  print "Share of visible photon paths, mean over seeds (min-max in %). Two definitions"
  print "(the paper does not define it for the Markov chain methods; notes/equations.md):"
  print ""
  print "- **recorded, all**: recorded paths with a photon counted at some hit point within"
  print "  its *current* gather radius, over every pass (`visible_share`; the paper'\''s method"
  print "  includes its UPS preprocessing passes, pooled into its image);"
  print "- **recorded, chain**: the same over the Markov chain passes only"
  print "  (`chain_recorded_visible_share`);"
  print "- **candidates, r_vis**: traced candidate paths (uniform companions and mutations)"
  print "  visible under the fixed visibility radius r_vis = R_0"
  print "  (`chain_candidates_visible_share_rvis`); for UPS, its paths visible under r_vis"
  print "  (`uniform_pass_visible_share_rvis`, every 16th path). UPS has no chain: \"recorded, chain\" is -."
  print ""
  print "| scene | budget (paper) | method | iterations | photon paths | recorded, all | recorded, chain | candidates, r_vis | paper |"
  print "|---|---|---|---|---|---|---|---|---|"
  for (si = 1; si <= 3; si++) {
    s = scene_order[si]
    sort_budgets(s)  # rank 1 is the shorter budget
    for (r = 1; r <= nbudgets[s]; r++) {
      b = budget_list[s, r]
      for (mi = 1; mi <= nmethods; mi++) {
        m = method_order[mi]; k = s SUBSEP b SUBSEP m
        if (!cnt[k] || m == "pt") continue  # no photons
        pm = (m ~ /^ours/) ? "ours" : (m ~ /^rapt/) ? "rapt" : m
        pv = ((s, r, pm) in paper) ? paper[s, r, pm] : "-"
        chain = (m == "ups") ? "-" : cell(k, "chain")
        cand = (m == "ups") ? cell(k, "unirvis") : cell(k, "cand")
        printf "| %s | %s s (%s) | %s | %.0f | %.3g | %s | %s | %s | %s |\n", s, b, ((s, r) in ptime) ? ptime[s, r] : "-", m, iters[k] / cnt[k], paths[k] / cnt[k], cell(k, "vis"), chain, cand, pv
      }
    }
  }
  print ""
  print "The paper reports one column per method (UPS, RAPT, ours); both of our"
  print "exchanges are set beside its \"ours\". Seeds per row: the runs in `shares.csv`."
  print "The path tracer (pt) shoots no photons: it has no row."
}' "$shares" > "$dir/table1.md"

# Equal-time errors: each seed's last row (the image at the budget).
awk -F, "$awk_common"'
NR == 1 { next }
{
  run = $1 SUBSEP $2 SUBSEP $3 SUBSEP $4
  if (!(run in last_it) || $5 + 0 >= last_it[run]) { last_it[run] = $5 + 0; last_rmse[run] = $8; last_rel[run] = $9; last_t[run] = $7 }
}
END {
  for (run in last_it) {
    split(run, p, SUBSEP); k = p[1] SUBSEP p[2] SUBSEP p[3]
    n[k]++; r = last_rmse[run] + 0; q = last_rel[run] + 0
    sr[k] += r; sq[k] += q; st[k] += last_t[run]
    if (!(k in rlo) || r < rlo[k]) rlo[k] = r; if (!(k in rhi) || r > rhi[k]) rhi[k] = r
    if (!(k in qlo) || q < qlo[k]) qlo[k] = q; if (!(k in qhi) || q > qhi[k]) qhi[k] = q
    add_budget(p[1], p[2])
  }
  print "# Equal-time errors"
  print ""
  print "The image at each budget against the reference: mean over seeds (min-max);"
  print "relMSE uses eps = 0.01. \"vs ups\" (\"vs rapt\") is the mean RMSE over UPS'\''s (RAPT'\''s)"
  print "mean RMSE at the same budget: below 1, the method beats it. pt: the path tracer at"
  print "the same budget (rounds of one path per pixel)."
  print ""
  print "| scene | budget (s) | method | seeds | render seconds | RMSE | relMSE | RMSE vs ups | RMSE vs rapt |"
  print "|---|---|---|---|---|---|---|---|---|"
  for (si = 1; si <= 3; si++) {
    s = scene_order[si]
    sort_budgets(s)
    for (bi = 1; bi <= nbudgets[s]; bi++) {
      b = budget_list[s, bi]; ku = s SUBSEP b SUBSEP "ups"
      for (mi = 1; mi <= nmethods; mi++) {
        m = method_order[mi]; k = s SUBSEP b SUBSEP m
        if (!n[k]) continue
        kr = s SUBSEP b SUBSEP "rapt"
        ratio = (n[ku] && sr[ku] > 0) ? sprintf("%.2f", (sr[k] / n[k]) / (sr[ku] / n[ku])) : "-"
        ratio_rapt = (n[kr] && sr[kr] > 0) ? sprintf("%.2f", (sr[k] / n[k]) / (sr[kr] / n[kr])) : "-"
        printf "| %s | %s | %s | %d | %.1f | %.4g (%.4g-%.4g) | %.4g (%.4g-%.4g) | %s | %s |\n", s, b, m, n[k], st[k] / n[k], sr[k] / n[k], rlo[k], rhi[k], sq[k] / n[k], qlo[k], qhi[k], ratio, ratio_rapt
      }
    }
  }
}' "$errors" > "$dir/equal_time.md"

# Curves for the plots: per (scene, budget, method), the checkpoints every
# seed has, as mean seconds, mean/min/max RMSE and relMSE; then the images
# at the budget (each seed's last row) as one more point.
rm -f "$dir"/plots/data/*.dat
awk -F, -v out="$dir/plots/data" '
NR == 1 { next }
{
  k = $1 "_" $2 "_" $3; run = k SUBSEP $4
  if (!(k in nseed_seen) ) nseed_seen[k] = 0
  if (!((k, $4) in seed_seen)) { seed_seen[k, $4] = 1; nseed_seen[k]++ }
  if ($10 == "checkpoint") {
    c = k SUBSEP $5; n[c]++; t[c] += $7; add(c, $8, $9)
    if (!((k, $5) in its)) { its[k, $5] = 1; ni[k]++; itl[k, ni[k]] = $5 + 0 }
  }
  if (!(run in last) || $5 + 0 >= last[run]) { last[run] = $5 + 0; lt[run] = $7; lr[run] = $8; lq[run] = $9 }
}
function add(c, r, q) {
  sr[c] += r; sq[c] += q
  if (!(c in rlo) || r + 0 < rlo[c]) rlo[c] = r + 0; if (!(c in rhi) || r + 0 > rhi[c]) rhi[c] = r + 0
  if (!(c in qlo) || q + 0 < qlo[c]) qlo[c] = q + 0; if (!(c in qhi) || q + 0 > qhi[c]) qhi[c] = q + 0
}
END {
  for (run in last) { split(run, p, SUBSEP); f = p[1] SUBSEP "final"; n[f]++; t[f] += lt[run]; it[f] += last[run]; add(f, lr[run], lq[run]) }
  for (k in ni) {
    file = out "/" k ".dat"
    print "# iteration mean_seconds mean_rmse min_rmse max_rmse mean_relmse min_relmse max_relmse seeds" > file
    m = ni[k]
    for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (itl[k, j] < itl[k, i]) { x = itl[k, i]; itl[k, i] = itl[k, j]; itl[k, j] = x }
    lastt = 0
    for (i = 1; i <= m; i++) {
      c = k SUBSEP itl[k, i]
      if (n[c] < nseed_seen[k]) continue
      lastt = t[c] / n[c]
      printf "%d %.6g %.6g %.6g %.6g %.6g %.6g %.6g %d\n", itl[k, i], lastt, sr[c] / n[c], rlo[c], rhi[c], sq[c] / n[c], qlo[c], qhi[c], n[c] > file
    }
    f = k SUBSEP "final"
    if (n[f] && t[f] / n[f] > lastt)
      printf "%d %.6g %.6g %.6g %.6g %.6g %.6g %.6g %d\n", it[f] / n[f], t[f] / n[f], sr[f] / n[f], rlo[f], rhi[f], sq[f] / n[f], qlo[f], qhi[f], n[f] > file
    close(file)
  }
}' "$errors"

# Time to reach RMSE levels, on the longest budget of each scene. The
# levels are multiples of the worst UPS seed's RMSE at that budget (so UPS
# reaches 1x in every seed by construction); each seed's first crossing is
# interpolated linearly in log(seconds) against log(RMSE) between the two
# checkpoints around it, and is "< t1" when the first checkpoint is already
# below. A level that some seed never reaches is "not reached" with the
# count of seeds that did.
awk -F, "$awk_common"'
NR == 1 { next }
{
  s = $1; b = $2 + 0
  if (!(s in maxb) || b > maxb[s]) maxb[s] = b
  row[++nr] = $0
}
END {
  nl = split("3 2 1.5 1 0.75 0.5", mult, " ")
  for (i = 1; i <= nr; i++) {
    split(row[i], f, ",")
    if (f[2] + 0 != maxb[f[1]]) continue
    run = f[1] SUBSEP f[3] SUBSEP f[4]
    if (!(run in np)) { nseeds[f[1], f[3]]++; runs[++nruns] = run }
    np[run]++; T[run, np[run]] = f[7] + 0; R[run, np[run]] = f[8] + 0; I[run, np[run]] = f[5] + 0
    if (f[3] == "ups" && !(f[1] in upsworst)) upsworst[f[1]] = 0
  }
  # sort each run by iteration (checkpoints then the final row)
  for (ri = 1; ri <= nruns; ri++) {
    run = runs[ri]; m = np[run]
    for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (I[run, j] < I[run, i]) {
      x = I[run, i]; I[run, i] = I[run, j]; I[run, j] = x; x = T[run, i]; T[run, i] = T[run, j]; T[run, j] = x; x = R[run, i]; R[run, i] = R[run, j]; R[run, j] = x }
    split(run, p, SUBSEP)
    if (p[2] == "ups" && R[run, m] > upsworst[p[1]]) upsworst[p[1]] = R[run, m]
  }
  print "# Time to reach RMSE levels"
  print ""
  print "Render seconds until the RMSE first falls to each level, on the longest budget"
  print "of each scene; mean over seeds (min-max). Levels: multiples of the worst UPS seed'\''s"
  print "RMSE at that budget, so 1x is what UPS reaches in every seed by the end. Interpolated"
  print "in log-log between checkpoints (iterations 1, 2, 4, ..., and the image at the budget)."
  print "\"speedup\" is the UPS time over the method'\''s time at 1x."
  for (si = 1; si <= 3; si++) {
    s = scene_order[si]
    if (!(s in upsworst)) continue
    delete t1
    print ""
    printf "## %s (budget %s s; UPS worst RMSE %.4g)\n\n", s, maxb[s], upsworst[s]
    printf "| method |"; for (l = 1; l <= nl; l++) printf " %sx = %.4g |", mult[l], mult[l] * upsworst[s]; print " speedup at 1x |"
    printf "|---|"; for (l = 1; l <= nl; l++) printf "---|"; print "---|"
    for (mi = 1; mi <= nmethods; mi++) {
      meth = method_order[mi]
      if (!nseeds[s, meth]) continue
      printf "| %s |", meth
      for (l = 1; l <= nl; l++) {
        level = mult[l] * upsworst[s]; reached = 0; sum = 0; lo = -1; hi = -1; below_first = 0
        for (ri = 1; ri <= nruns; ri++) {
          run = runs[ri]; split(run, p, SUBSEP)
          if (p[1] != s || p[2] != meth) continue
          tt = -1
          for (i = 1; i <= np[run]; i++) {
            if (R[run, i] <= level) {
              if (i == 1) { tt = T[run, 1]; below_first = 1 }
              else if (R[run, i - 1] > 0 && R[run, i] > 0 && T[run, i - 1] > 0) {
                a = (log(level) - log(R[run, i - 1])) / (log(R[run, i]) - log(R[run, i - 1]))
                tt = exp(log(T[run, i - 1]) + a * (log(T[run, i]) - log(T[run, i - 1])))
              } else tt = T[run, i]
              break
            }
          }
          if (tt < 0) continue
          reached++; sum += tt
          if (lo < 0 || tt < lo) lo = tt; if (hi < 0 || tt > hi) hi = tt
        }
        if (reached < nseeds[s, meth]) printf " not reached (%d of %d seeds) |", reached, nseeds[s, meth]
        else printf " %s%.3g (%.3g-%.3g) |", below_first ? "< " : "", sum / reached, lo, hi
        if (mult[l] == 1) { t1[meth] = (reached == nseeds[s, meth]) ? sum / reached : -1 }
      }
      if (meth == "ups" || t1["ups"] <= 0 || t1[meth] <= 0) printf " %s |\n", (meth == "ups") ? "1" : "-"
      else printf " %.2f |\n", t1["ups"] / t1[meth]
    }
  }
}' "$errors" > "$dir/time_to_rmse.md"

# Cost: per run, the counters behind the photon pass's throughput; a "new
# state" is an accepted mutation or exchange (a UPS path is always new).
cost=$dir/cost.csv
echo "scene,budget_seconds,method,seed,iterations,photon_paths,photon_pass_seconds,render_seconds,map_seconds,chain_paths,chain_candidates,mutations,acceptance_rate,exchanges" > "$cost"
tail -n +2 "$manifest" | while IFS=$'\t' read -r scene budget method seed _w _h _photons _exposure _ref run; do
  finished "$run" || continue
  s=$run/stats.json
  line="$scene,$budget,$method,$seed"
  for k in iterations photon_paths photon_pass_seconds render_seconds map_seconds chain_paths chain_candidates mutations acceptance_rate exchanges; do
    line="$line,$(json_number "$s" "$k")"
  done
  echo "$line" >> "$cost"
done
awk -F, "$awk_common"'
function num(x) { return (x == "nan" || x == "") ? 0 : x + 0 }
NR == 1 { next }
{
  k = $1 SUBSEP $2 SUBSEP $3; n[k]++
  it[k] += $5; pp[k] += $6; ps[k] += $7; rs[k] += $8; ms[k] += num($9)
  cp = num($10); muts[k] += num($12); chain[k] += cp
  news = (cp > 0) ? num($12) * num($13) + num($14) + ($6 - cp) : $6   # chain: accepted proposals, plus the UPS preprocessing paths
  nw[k] += news
  add_budget($1, $2)
}
END {
  print "# Where the time goes"
  print ""
  print "Means over seeds. \"paths/s\": photon paths recorded per second of photon pass"
  print "(a chain step records one path, new or repeated); \"new/s\": of them, the ones"
  print "that are new (UPS: all; chain: accepted mutations and exchanges, plus the"
  print "preprocessing UPS paths of ours); \"traced per path\": candidate paths traced"
  print "per chain step (the uniform companion and, when it is invisible, a mutation);"
  print "\"photon pass\": its share of the render time (the rest: eye pass, kd-tree,"
  print "statistics, maps); \"maps\": seconds spent building the maps of Eq. (6)-(10)."
  print ""
  print "| scene | budget (s) | method | iterations | paths/s | new/s | traced per path | photon pass | maps (s) |"
  print "|---|---|---|---|---|---|---|---|---|"
  for (si = 1; si <= 3; si++) {
    s = scene_order[si]
    sort_budgets(s)
    for (bi = 1; bi <= nbudgets[s]; bi++) {
      b = budget_list[s, bi]
      for (mi = 1; mi <= nmethods; mi++) {
        m = method_order[mi]; k = s SUBSEP b SUBSEP m
        if (!n[k] || m == "pt") continue  # no photon pass
        tpp = (chain[k] > 0) ? sprintf("%.2f", (chain[k] + muts[k]) / chain[k]) : "-"
        printf "| %s | %s | %s | %.0f | %.0fK | %.0fK | %s | %.1f %% | %.3f |\n", s, b, m, it[k] / n[k], (ps[k] > 0) ? pp[k] / ps[k] / 1000 : 0, (ps[k] > 0) ? nw[k] / ps[k] / 1000 : 0, tpp, (rs[k] > 0) ? 100 * ps[k] / rs[k] : 0, ms[k] / n[k]
      }
    }
  }
}' "$cost" > "$dir/cost.md"

echo "summarize.sh: wrote $dir/{errors.csv,shares.csv,table1.md,equal_time.md,time_to_rmse.md,cost.csv,cost.md} and $(find "$dir/plots/data" -name '*.dat' | wc -l) curves"
