#!/usr/bin/env bash
# The tables and plots of the mechanism at equal iterations
# (variance_mechanism.sh calls it; it can be rerun alone on finished runs):
#
#   tests/experiments/mechanism_report.sh OUT TOOL ITERATIONS MAP_SEED "SCENES" "METHODS" "SEEDS" "CHECKPOINTS" DOOR_REF DARKROOM_REF ["BUDGETS"]
#
# BUDGETS: "scene:seconds ..." (e.g. "door:37.5 darkroom:225"), the budgets
# at which the break-even is also extrapolated (below).
#
# Per scene and checkpoint, tests/tools/variance_bins (TOOL) over the seeds'
# images, with ours' maps of seed MAP_SEED binning the pixels: visual
# importance V (Eq. (8), deciles), scalar importance m (Eq. (10), deciles),
# the scale map S (Eq. (9), by its branches: S = 1, 1 < S < 5, S >= 5,
# i.e. dense, middle, magnified), and the share of ours' seeds whose S
# magnified the pixel (S >= 5). Then the photons per pixel of each
# method (its dump's photon distribution, mean over seeds). Writes
#   OUT/bins.csv   scene,iteration,quantity (radiance or photons), then
#                  variance_bins' columns
#   OUT/law.csv    scene,method,iteration,variance,slope (of log variance
#                  in log iterations from the previous checkpoint)
#   OUT/cost.csv   per run: CPU seconds and the phases' wall seconds
#   OUT/mechanism.md, OUT/plots/<scene>_variance_ratio.png (gnuplot)
# Only finished runs (final.csv and command.txt) count; a seed is used
# when every method has it.
set -euo pipefail
out=$1 tool=$2 iterations=$3 map_seed=$4 scenes=$5 methods=$6 seeds=$7 checkpoints=$8
declare -A ref=([door]=$9 [darkroom]=${10})
budgets=${11:-}
here=$(dirname "$0")
# shellcheck source=tests/experiments/runs_lib.sh
. "$here/runs_lib.sh"
run_dir() { echo "$out/runs/$1_i${iterations}_$2_s$3"; }
finished() { [ -f "$1/final.csv" ] && [ -f "$1/command.txt" ]; }
# The tool's edges for S: its branches (1 exactly; exp(1 - r) in (1, e^0.7];
# 1 + k exp(1 - r) >= 1 + k e^0.7 > 9 for the paper's delta and k).
s_edges=1.000001,5
share_edges=0.001,0.26,0.51,0.76,0.999

bins=$out/bins.csv
header=
: > "$bins.tmp"
declare -A used_seeds
for scene in $scenes; do
  use=""
  for s in $seeds; do
    ok=1
    for m in $methods; do finished "$(run_dir "$scene" "$m" "$s")" || ok=0; done
    [ "$ok" = 1 ] && use="$use $s"
  done
  use=${use# }
  used_seeds[$scene]=$use
  n_used=$(wc -w <<<"$use")
  if [ "$n_used" -lt 2 ]; then echo "mechanism_report.sh: $scene: $n_used seeds with every method finished, need 2" >&2; continue; fi
  in_list "$map_seed" "$use" || { echo "mechanism_report.sh: $scene: the map seed $map_seed is not finished" >&2; continue; }
  dump=$(run_dir "$scene" ours-mh "$map_seed")/dump
  scale_maps=()
  for s in $use; do scale_maps+=("$(run_dir "$scene" ours-mh "$s")/dump/scale.exr"); done
  maps=(--map V "$dump/visual.exr" --map m "$dump/scalar.exr" --map S "$dump/scale.exr" --edges "$s_edges"
        --share S_share 5 "${scale_maps[@]}" --edges "$share_edges")
  for c in $checkpoints; do
    args=()
    for m in $methods; do
      args+=(--method "$m")
      for s in $use; do args+=("$(run_dir "$scene" "$m" "$s")/render.iter$(printf '%04d' "$c").exr"); done
    done
    "$tool" --reference "${ref[$scene]}" "${maps[@]}" "${args[@]}" > "$out/tool.csv"
    [ -n "$header" ] || { header="scene,iteration,quantity,$(head -n 1 "$out/tool.csv")"; echo "$header" >> "$bins.tmp"; }
    tail -n +2 "$out/tool.csv" | sed "s/^/$scene,$c,radiance,/" >> "$bins.tmp"
  done
  args=()
  for m in $methods; do
    args+=(--method "$m")
    for s in $use; do args+=("$(run_dir "$scene" "$m" "$s")/dump/photon_distribution.exr"); done
  done
  "$tool" --bootstrap 0 "${maps[@]}" "${args[@]}" > "$out/tool.csv"
  tail -n +2 "$out/tool.csv" | sed "s/^/$scene,$iterations,photons,/" >> "$bins.tmp"
done
rm -f "$out/tool.csv"
mv "$bins.tmp" "$bins"

# The variance's law: the whole image's variance at each checkpoint.
awk -F, 'NR > 1 && $3 == "radiance" && $4 == "image" { print $1, $9, $2, $12 }' "$bins" | sort -k1,1 -k2,2 -k3,3n |
  awk 'BEGIN { print "scene,method,iteration,variance,slope" }
       { k = $1 "," $2; s = (k == pk && pv > 0 && $4 > 0) ? sprintf("%.3f", log($4 / pv) / log($3 / pi)) : "-"
         print k "," $3 "," $4 "," s; pk = k; pv = $4; pi = $3 }' > "$out/law.csv"

# Cost per run: CPU seconds (cpu_seconds.txt) and the phases of stats.json
# (wall clock, so loaded by whatever else ran).
{
  echo "scene,method,seed,iterations,cpu_seconds,render_seconds,photon_pass_seconds,eye_pass_seconds,kdtree_seconds,statistics_seconds,map_seconds,photon_paths,visible_share,chain_recorded_visible_share,chain_candidates_visible_share_rvis,uniform_pass_visible_share_rvis"
  for scene in $scenes; do
    for m in $methods; do
      for s in ${used_seeds[$scene]:-}; do
        d=$(run_dir "$scene" "$m" "$s")
        line="$scene,$m,$s,$(json_number "$d/stats.json" iterations),$(cat "$d/cpu_seconds.txt" 2>/dev/null || echo -)"
        for k in render_seconds photon_pass_seconds eye_pass_seconds kdtree_seconds statistics_seconds map_seconds photon_paths \
                 visible_share chain_recorded_visible_share chain_candidates_visible_share_rvis uniform_pass_visible_share_rvis; do
          line="$line,$(json_number "$d/stats.json" "$k")"
        done
        echo "$line"
      done
    done
  done
} > "$out/cost.csv"

# The tables.
last=${checkpoints##* }
awk -F, -v last="$last" -v iterations="$iterations" -v map_seed="$map_seed" -v methods="$methods" '
function f(x, d) { return (x == "-" || x == "") ? "-" : sprintf("%." d "g", x) }
function iv(x, a, b) { return (x == "-") ? "-" : sprintf("%.3g (%.3g-%.3g)", x, a, b) }
function pct(x) { return (x == "-") ? "-" : sprintf("%+.1f %%", 100 * x) }
function sqbias(k) { return (v[k, 23] == "-") ? "-" : v[k, 23] - ((v[k, 24] == "-") ? 0 : v[k, 24]) }
function pctiv(x, a, b) { return (x == "-") ? "-" : sprintf("%+.1f %% (%+.1f to %+.1f)", 100 * x, 100 * a, 100 * b) }
FILENAME ~ /law.csv$/ { if (FNR > 1) { slope[$1, $2, $3] = $5 } ; next }
FILENAME ~ /cost.csv$/ {
  if (FNR == 1) next
  k = $1 SUBSEP $2; nc[k]++; cpu[k] += $5; it[k] += $4; rs[k] += $6; pp[k] += $7
  next
}
FNR == 1 { next }
{
  sc = $1; i = $2; q = $3; map = $4; bin = $5; m = $9
  k = sc SUBSEP i SUBSEP q SUBSEP map SUBSEP bin SUBSEP m
  for (c = 4; c <= NF; c++) v[k, c] = $c
  if (!((sc) in sseen)) { sseen[sc] = 1; sl[++ns] = sc }
  if (!((sc, map, bin) in bseen)) { bseen[sc, map, bin] = 1; nb[sc, map]++; bl[sc, map, nb[sc, map]] = bin }
  if (!((sc, i) in iseen) && q == "radiance") { iseen[sc, i] = 1; ni[sc]++; il[sc, ni[sc]] = i }
}
function row_bins(sc, map, title,    b, bin, k0, m, line, mi, ko, kp, kpu) {
  printf "\n**%s** (%s, seed %s of ours; %d iterations; variance: the mean per-pixel variance over seeds, x 1e-3; ratio: over UPS'\''s, with its 95 %% bootstrap interval; photons: per pixel over the run, over UPS'\''s; UPS error: the bin'\''s share of UPS'\''s summed variance)\n\n", title, map, map_seed, last
  printf "| bin | %s | pixels | UPS variance | UPS error share |", map
  for (mi = 2; mi <= nm; mi++) printf " %s photons | %s variance ratio |", ml[mi], ml[mi]
  print ""
  printf "|---|---|---|---|---|"; for (mi = 2; mi <= nm; mi++) printf "---|---|"; print ""
  for (b = 1; b <= nb[sc, map]; b++) {
    bin = bl[sc, map, b]
    k0 = sc SUBSEP last SUBSEP "radiance" SUBSEP map SUBSEP bin SUBSEP ml[1]
    if (!((k0, 4) in v)) continue
    kpu = sc SUBSEP iterations SUBSEP "photons" SUBSEP map SUBSEP bin SUBSEP ml[1]
    printf "| %s | %s-%s | %s | %.3g | %.1f %% |", bin, f(v[k0, 6], 3), f(v[k0, 7], 3), v[k0, 8], 1000 * v[k0, 12], 100 * v[k0, 18]
    for (mi = 2; mi <= nm; mi++) {
      ko = sc SUBSEP last SUBSEP "radiance" SUBSEP map SUBSEP bin SUBSEP ml[mi]
      kp = sc SUBSEP iterations SUBSEP "photons" SUBSEP map SUBSEP bin SUBSEP ml[mi]
      printf " %s | %s |", ((kp, 11) in v && v[kpu, 11] > 0) ? sprintf("%.2fx", v[kp, 11] / v[kpu, 11]) : "-", iv(v[ko, 15], v[ko, 16], v[ko, 17])
    }
    print ""
  }
}
function bias_bins(sc, map, title,    b, bin, mi, k) {
  printf "\n**Bias, %s** (%d iterations; the mean over seeds against the reference: the bin'\''s mean over the reference'\''s, minus 1, with its 95 %% bootstrap interval; squared bias over variance: the squared bias per pixel, corrected for the noise of the seeds'\'' mean and, where the reference has a sigma layer, for its noise, over the variance)\n\n", title, last
  printf "| bin | %s |", map; for (mi = 1; mi <= nm; mi++) printf " %s bias | %s bias^2 / variance |", ml[mi], ml[mi]; print ""
  printf "|---|---|"; for (mi = 1; mi <= nm; mi++) printf "---|---|"; print ""
  for (b = 1; b <= nb[sc, map]; b++) {
    bin = bl[sc, map, b]
    k = sc SUBSEP last SUBSEP "radiance" SUBSEP map SUBSEP bin SUBSEP ml[1]
    if (!((k, 4) in v)) continue
    printf "| %s | %s |", bin, (map == "image") ? "-" : f(v[k, 6], 3) "-" f(v[k, 7], 3)
    for (mi = 1; mi <= nm; mi++) {
      k = sc SUBSEP last SUBSEP "radiance" SUBSEP map SUBSEP bin SUBSEP ml[mi]
      printf " %s | %s |", pctiv(v[k, 20], v[k, 21], v[k, 22]), (v[k, 12] > 0 && v[k, 23] != "-") ? sprintf("%.2f", sqbias(k) / v[k, 12]) : "-"
    }
    print ""
  }
}
END {
  nm = split(methods, ml, " ")
  print "# The mechanism at equal iterations and equal photon paths"
  print ""
  print "tests/experiments/variance_mechanism.sh (notes/results.md, \"The mechanism at equal"
  print "iterations\"): each method at the same iterations and photon paths per pass (ours"
  print "includes its 10 UPS preprocessing passes), several seeds; per pixel the mean of the"
  print "three channels, its variance over seeds; the reference'\''s own noise is not taken out."
  for (si = 1; si <= ns; si++) {
    sc = sl[si]
    printf "\n## %s\n\n", sc
    k = sc SUBSEP il[sc, 1] SUBSEP "radiance" SUBSEP "image" SUBSEP "all" SUBSEP ml[1]
    printf "%s seeds per method.\n\n", v[k, 10]
    print "**The whole image** (variance and MSE x 1e-3; ratio: over UPS'\''s at the same iterations, 95 % bootstrap interval over seeds; slope: of log variance in log iterations since the previous checkpoint; bias^2: the mean squared bias per pixel, corrected for the noise of the seeds'\'' mean and, where the reference has a sigma layer, for its noise (ref noise^2))"
    print ""
    print "| iterations | method | variance | variance ratio | slope | bias^2 | ref noise^2 | MSE | bias^2 share of MSE |"
    print "|---|---|---|---|---|---|---|---|---|"
    for (ii = 1; ii <= ni[sc]; ii++) for (mi = 1; mi <= nm; mi++) {
      i = il[sc, ii]; k = sc SUBSEP i SUBSEP "radiance" SUBSEP "image" SUBSEP "all" SUBSEP ml[mi]
      sb = sqbias(k)
      printf "| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", i, ml[mi], iv(1000 * v[k, 12], 1000 * v[k, 13], 1000 * v[k, 14]), (mi == 1) ? "1" : iv(v[k, 15], v[k, 16], v[k, 17]),
        slope[sc, ml[mi], i], (sb == "-") ? "-" : f(1000 * sb, 3), (v[k, 24] == "-") ? "-" : f(1000 * v[k, 24], 3), f(1000 * v[k, 25], 3), (v[k, 25] > 0 && sb != "-") ? sprintf("%.0f %%", 100 * sb / v[k, 25]) : "-"
    }
    print ""
    print "**Cost** (CPU seconds per iteration, mean over seeds, and over UPS'\''s; the photon pass'\''s share of the render'\''s wall seconds)"
    print ""
    print "| method | CPU s per iteration | over UPS | photon pass share |"
    print "|---|---|---|---|"
    ku = sc SUBSEP ml[1]
    for (mi = 1; mi <= nm; mi++) {
      k = sc SUBSEP ml[mi]
      if (!nc[k]) continue
      printf "| %s | %.4f | %.2f | %.1f %% |\n", ml[mi], cpu[k] / it[k], (cpu[k] / it[k]) / (cpu[ku] / it[ku]), 100 * pp[k] / rs[k]
    }
    row_bins(sc, "V", "By visual importance (Eq. (8))")
    row_bins(sc, "m", "By scalar importance (Eq. (10))")
    row_bins(sc, "S", "By the scale map (Eq. (9): bin 0 S = 1, 1 the middle branch, 2 magnified)")
    row_bins(sc, "S_share", "By the share of ours'\'' seeds whose scale map magnified the pixel (bin 0: none, 5: all)")
    bias_bins(sc, "image", "whole image")
    bias_bins(sc, "V", "by visual importance")
  }
}' "$out/law.csv" "$out/cost.csv" "$bins" > "$out/mechanism.md"

# The break-even: what a chain iteration may cost for the method to match
# UPS (and ours to match RAPT) at equal time, from the curves above.
awk -F, -v last="$last" -v methods="$methods" -v budgets="$budgets" '
# The MSE of method k at n iterations, extrapolated from the last
# checkpoint: variance as n^-a, squared bias (less the reference'\''s noise)
# as n^-b, both from UPS'\''s curves.
function mse_law(k, n) { return Vl[k] * (n / last) ^ (-a) + Bl[k] * (n / last) ^ (-b) + rn }
function solve_law(k, target,    lo, hi, mid, i) {
  lo = 1; hi = 1e9
  for (i = 0; i < 200; i++) { mid = sqrt(lo * hi); if (mse_law(k, mid) > target) lo = mid; else hi = mid }
  return mid
}
function lerp_n(curve, np, target,    i, a, n1, n2, m1, m2) {
  # The iterations at which the curve (log-log, piecewise linear through
  # its checkpoints, the last segment extended either way) reaches target.
  for (i = 1; i < np; i++) if (curve[i, 2] >= target && curve[i + 1, 2] <= target) break
  if (i >= np) i = (curve[1, 2] < target) ? 1 : np - 1
  n1 = curve[i, 1]; n2 = curve[i + 1, 1]; m1 = curve[i, 2]; m2 = curve[i + 1, 2]
  if (!(m1 > 0 && m2 > 0 && m1 != m2)) return -1
  a = (log(target) - log(m1)) / (log(m2) - log(m1))
  return exp(log(n1) + a * (log(n2) - log(n1)))
}
function lerp_m(curve, np, n,    i, a) {
  # The curve at n iterations (log-log, as above).
  for (i = 1; i < np - 1 && curve[i + 1, 1] < n; i++) ;
  a = (log(n) - log(curve[i, 1])) / (log(curve[i + 1, 1]) - log(curve[i, 1]))
  return exp(log(curve[i, 2]) + a * (log(curve[i + 1, 2]) - log(curve[i, 2])))
}
function step(t) { return (t - 1 + p) / p }
FILENAME ~ /cost.csv$/ { if (FNR > 1) { k = $1 SUBSEP $2; cpu[k] += $5; it[k] += $4; rs[k] += $6; pp[k] += $7 }; next }
FNR == 1 { next }
$3 == "radiance" && $4 == "image" {
  k = $1 SUBSEP $9
  if (!(($1) in sseen)) { sseen[$1] = 1; sl[++ns] = $1 }
  np[k]++; V[k, np[k], 1] = $2; V[k, np[k], 2] = $12; M[k, np[k], 1] = $2; M[k, np[k], 2] = $25
  Mlo[k, np[k], 1] = $2; Mlo[k, np[k], 2] = $26; Mhi[k, np[k], 1] = $2; Mhi[k, np[k], 2] = $27
  if ($2 == last) { rho[k] = $15; rlo[k] = $16; rhi[k] = $17; mse_last[k] = $25; Vl[k] = $12; Braw[k] = $23; RN[$1] = ($24 == "-") ? 0 : $24 }
  if ($2 != last) { Bprev[k] = $23; Nprev[k] = $2 }
}
END {
  nm = split(methods, ml, " ")
  for (si = 1; si <= ns; si++) {
    sc = sl[si]; ku = sc SUBSEP ml[1]
    # UPS variance slope: least squares in log-log over the checkpoints from 64 on.
    sx = sy = sxx = sxy = c = 0
    for (i = 1; i <= np[ku]; i++) if (V[ku, i, 1] >= 64 && V[ku, i, 2] > 0) { x = log(V[ku, i, 1]); y = log(V[ku, i, 2]); sx += x; sy += y; sxx += x * x; sxy += x * y; c++ }
    a = (c >= 2) ? -(c * sxy - sx * sy) / (c * sxx - sx * sx) : 0.7
    p = pp[ku] / rs[ku]
    rn = RN[sc]
    b = (Bprev[ku] - rn > 0 && Braw[ku] - rn > 0) ? -log((Braw[ku] - rn) / (Bprev[ku] - rn)) / log(last / Nprev[ku]) : 0
    for (mi = 1; mi <= nm; mi++) { k = sc SUBSEP ml[mi]; Bl[k] = Braw[k] - rn }
    budget = ""; nb = split(budgets, bl, " "); for (i = 1; i <= nb; i++) { split(bl[i], kv, ":"); if (kv[1] == sc) budget = kv[2] }
    printf "\n## Break-even, %s\n\n", sc
    printf "The variance of UPS falls as N^-%.3f (least squares over the checkpoints from 64 on; SPPM with Eq. (13): N^-0.7). ", a
    printf "A UPS iteration spends %.1f %% of its time in the photon pass; a chain iteration is modelled as the same per-pixel work plus its photon pass, a chain step costing k UPS paths, so its time over UPS'\''s is T = 1 - p + k p. ", 100 * p
    printf "At equal time a method doing its iterations T times slower runs N / T of them: its variance is rho T^a of UPS'\''s (rho at equal iterations); it matches UPS at T = rho^(-1/a). "
    printf "With the bias (same radii at the same iteration), the MSE break-even is read off the method'\''s own MSE curve: the iterations N* where it reaches UPS'\''s MSE at %s iterations, T = %s / N*.\n\n", last, last
    nu = (budget != "" && cpu[ku] > 0) ? budget / (cpu[ku] / it[ku]) : 0
    if (nu > 0) printf "Extrapolated to a budget of %s s (UPS doing %.0f iterations at its CPU seconds per iteration): each method'\''s variance and squared bias at %s iterations carried on as N^-%.3f and N^-%.3f (UPS'\''s squared bias, less the reference'\''s noise, from %s to %s iterations), which the radii of Eq. (13) make the same for every method.\n\n", budget, nu, last, a, b, Nprev[ku], last
    printf "| method | variance per path over UPS (rho) | CPU time per iteration over UPS (T) | step cost now (UPS paths) | variance at equal time over UPS | break-even T, variance | break-even step, variance | MSE at equal time over UPS (%s UPS iterations) | break-even step, MSE |%s\n", last, (nu > 0) ? sprintf(" MSE at equal time, %s s | break-even step, MSE, %s s |", budget, budget) : ""
    print "|---|---|---|---|---|---|---|---|---|" ((nu > 0) ? "---|---|" : "")
    for (mi = 2; mi <= nm; mi++) {
      k = sc SUBSEP ml[mi]
      if (!(k in rho) || !it[k]) continue
      T = (cpu[k] / it[k]) / (cpu[ku] / it[ku])
      tb = rho[k] ^ (-1 / a); tblo = rhi[k] ^ (-1 / a); tbhi = rlo[k] ^ (-1 / a)
      delete cu; delete cl; delete ch
      for (i = 1; i <= np[k]; i++) { cu[i, 1] = M[k, i, 1]; cu[i, 2] = M[k, i, 2]; cl[i, 1] = Mlo[k, i, 1]; cl[i, 2] = Mlo[k, i, 2]; ch[i, 1] = Mhi[k, i, 1]; ch[i, 2] = Mhi[k, i, 2] }
      target = mse_last[ku]
      ns_ = lerp_n(cu, np[k], target); nlo = lerp_n(ch, np[k], target); nhi = lerp_n(cl, np[k], target)
      mse_eq = lerp_m(cu, np[k], last / T) / target
      kb = (ns_ > 0) ? step(last / ns_) : -1; kblo = (nlo > 0) ? step(last / nlo) : -1; kbhi = (nhi > 0) ? step(last / nhi) : -1
      ext = ""
      if (nu > 0) { tu = mse_law(ku, nu); ext = sprintf(" %.2f | %.2f |", mse_law(k, nu / T) / tu, step(nu / solve_law(k, tu))) }
      printf "| %s | %.3f (%.3f-%.3f) | %.2f | %.2f | %.2f (%.2f-%.2f) | %.2f (%.2f-%.2f) | %.2f (%.2f-%.2f) | %.2f | %s |%s\n", ml[mi], rho[k], rlo[k], rhi[k], T, step(T),
        rho[k] * T ^ a, rlo[k] * T ^ a, rhi[k] * T ^ a, tb, tblo, tbhi, step(tb), step(tblo), step(tbhi), mse_eq,
        (kb > 0) ? sprintf("%.2f (%.2f-%.2f)", kb, kblo, kbhi) : "-", ext
    }
    # Ours against RAPT: the step cost at which ours, at its rho, matches RAPT at RAPT'\''s measured time.
    ko = sc SUBSEP "ours-mh"; kr = sc SUBSEP "rapt"
    if ((ko in rho) && (kr in rho) && it[kr]) {
      Tr = (cpu[kr] / it[kr]) / (cpu[ku] / it[ku])
      tb = Tr * (rho[ko] / rho[kr]) ^ (-1 / a)
      delete cu; for (i = 1; i <= np[ko]; i++) { cu[i, 1] = M[ko, i, 1]; cu[i, 2] = M[ko, i, 2] }
      delete cr; for (i = 1; i <= np[kr]; i++) { cr[i, 1] = M[kr, i, 1]; cr[i, 2] = M[kr, i, 2] }
      nr = lerp_m(cr, np[kr], last / Tr)
      ns_ = lerp_n(cu, np[ko], nr)
      printf "\nOurs against RAPT (RAPT at its measured T = %.2f): ours'\'' variance per path is %.3f of RAPT'\''s; it matches RAPT'\''s variance at equal time at T = %.2f, a chain step of %.2f UPS paths (variance), and RAPT'\''s MSE at T = %s, a step of %s UPS paths (MSE, at %s UPS iterations).\n",
        Tr, rho[ko] / rho[kr], tb, step(tb), (ns_ > 0) ? sprintf("%.2f", last / ns_) : "-", (ns_ > 0) ? sprintf("%.2f", step(last / ns_)) : "-", last
    }
  }
}' "$out/cost.csv" "$bins" >> "$out/mechanism.md"

# Table 1 at equal iterations: the shares of visible paths of each method.
awk -F, -v methods="$methods" -v last="$last" '
NR == 1 { next }
{ k = $1 SUBSEP $2; n[k]++; vs[k] += $13; cr[k] += $14; cc[k] += $15; ur[k] += $16; if (!(($1) in ss)) { ss[$1] = 1; sl[++ns] = $1 } }
END {
  nm = split(methods, ml, " ")
  print "\n## Shares of visible paths (Table 1), at " last " iterations\n"
  print "Means over seeds (tests/experiments/summarize.sh'\''s table1.md defines them): recorded: recorded paths with a photon"
  print "inside a hit point'\''s current radius, all passes; chain: the same over the chain passes; candidates: traced"
  print "candidates visible under r_vis = R_0 (UPS: its own paths under r_vis).\n"
  print "| scene | method | recorded, all | recorded, chain | candidates, r_vis |"
  print "|---|---|---|---|---|"
  for (si = 1; si <= ns; si++) for (mi = 1; mi <= nm; mi++) {
    k = sl[si] SUBSEP ml[mi]; if (!n[k]) continue
    printf "| %s | %s | %.1f %% | %s | %.1f %% |\n", sl[si], ml[mi], 100 * vs[k] / n[k], (mi == 1) ? "-" : sprintf("%.1f %%", 100 * cr[k] / n[k]), 100 * ((mi == 1) ? ur[k] : cc[k]) / n[k]
  }
}' "$out/cost.csv" >> "$out/mechanism.md"

# The plot: per bin of V, m and S at the last checkpoint, the variance over
# UPS's (top) and the photons per pixel over UPS's with UPS's share of the
# error (bottom). Data columns: bin, then per chain method variance ratio
# lo hi and photons over UPS's, then UPS's error share.
if command -v gnuplot > /dev/null; then
  mkdir -p "$out/plots/data"
  for scene in $scenes; do
    for map in V m S; do
      awk -F, -v sc="$scene" -v it="$last" -v full="$iterations" -v map="$map" -v methods="$methods" '
        BEGIN { nm = split(methods, ml, " ") }
        NR == 1 || $1 != sc || $4 != map { next }
        $3 == "radiance" && $2 == it { if (!($5 in seen)) { seen[$5] = 1; b[++n] = $5 }
          for (mi = 1; mi <= nm; mi++) if ($9 == ml[mi]) { r[$5, mi] = $15 " " $16 " " $17; if (mi == 1) share[$5] = $18 } }
        $3 == "photons" && $2 == full { for (mi = 1; mi <= nm; mi++) if ($9 == ml[mi]) ph[$5, mi] = $11 }
        END { printf "# bin"; for (mi = 2; mi <= nm; mi++) printf " %s_ratio lo hi %s_photons_over_ups", ml[mi], ml[mi]; print " ups_error_share"
              for (i = 1; i <= n; i++) { line = b[i]
                for (mi = 2; mi <= nm; mi++) line = line " " r[b[i], mi] " " ((ph[b[i], 1] > 0) ? ph[b[i], mi] / ph[b[i], 1] : 0)
                print line " " share[b[i]] } }' "$bins" > "$out/plots/data/${scene}_${map}.dat"
    done
    gnuplot <<EOF
set terminal pngcairo size 1200,700 font "DejaVu Sans,10"
set output "$out/plots/${scene}_variance_ratio.png"
set multiplot layout 2,3 title "$scene, $last iterations, equal photon paths: per-pixel variance over UPS's (95 % bootstrap over seeds), photons per pixel over UPS's, and where UPS's error is"
set grid ytics
set key top left
set style fill solid 0.2
set boxwidth 0.8
array F[3] = ["$out/plots/data/${scene}_V.dat", "$out/plots/data/${scene}_m.dat", "$out/plots/data/${scene}_S.dat"]
array L[3] = ["decile of V (Eq. 8), seed $map_seed of ours", "decile of m (Eq. 10)", "S (Eq. 9): 0 dense (S = 1), 1 middle, 2 magnified"]
array X[3] = [9.5, 9.5, 2.5]
set logscale y
do for [col=1:3] {
  f = F[col]; set xlabel L[col]; set xrange [-0.5:X[col]]
  set ylabel "variance / UPS variance"
  plot f u (\$1-0.1):2:3:4 w yerrorlines lc 1 t "rapt", f u (\$1+0.1):6:7:8 w yerrorlines lc 2 t "ours", 1 w l lc "black" dt 2 notitle
}
do for [col=1:3] {
  f = F[col]; set xlabel L[col]; set xrange [-0.5:X[col]]
  set ylabel "photons per pixel / UPS's"
  set y2label "UPS's share of its variance (%)"
  set y2range [0:*]
  set y2tics
  plot f u 1:(\$10*100) axes x1y2 w boxes lc "grey" t "UPS error share", f u 1:5 w lp lc 1 t "rapt photons", f u 1:9 w lp lc 2 t "ours photons"
  unset y2tics
  unset y2label
}
unset multiplot
EOF
  done
else
  echo "mechanism_report.sh: no gnuplot, no plots (make experiment-deps)" >&2
fi
echo "mechanism_report.sh: wrote $out/{bins.csv,law.csv,cost.csv,mechanism.md}"
