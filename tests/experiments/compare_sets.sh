#!/usr/bin/env bash
# compare's test of two sets of runs, measured (notes/formats.md, "Two sets
# of runs"; notes/results.md, "Sets of runs at equal iterations").
#
#   tests/experiments/compare_sets.sh MODE [OUT_DIR]
#
# false-alarms   PAIRS (200) pairs of sets of K = 8 runs of one procedure
#                with distinct seeds, for each of ups, rapt and ours on
#                Cornell 32x32, 8 iterations of 4000 photons: the share
#                called inconsistent, with its 95 % binomial interval.
#                About 20 min of one core per method.
# power          the share called inconsistent when the expected images
#                differ, TRIALS pairs of sets each: ours against the lamp
#                2 % brighter (Cornell 32x32, 8 x 4000 and 16 x 20000);
#                ours --paper against ours (Cornell 32x32, 64 x 20000);
#                rapt --paper against rapt (the Door opened 3 degrees,
#                80x60, 400 x 3125). Sets of K = 5 are the first five runs
#                of the K = 8 (Door: 10) sets. About 40 min of one core.
# cross-methods  door, darkroom and cornell at 64x48, 100 iterations of
#                5000 photons, R_0 the default: K = 10 runs each of ups,
#                rapt, ours and ours --paper (and a second set of ups),
#                each against the first set of ups. About 10 min of one core.
# quick-false-alarms, quick-power
#                the suite's short versions (ctest CompareSetsFalseAlarms,
#                CompareSetsPower; a few seconds each): exit 1 when the
#                rate or a verdict is not the one expected.
#
# Writes OUT_DIR/MODE.tsv (one line per comparison: case, trial, runs per
# side, p_value, consistent, mean_shift and its standard error, z_max) and
# OUT_DIR/MODE.md (the table); the runs (out/compare_sets/MODE, quick
# modes OUT_DIR/runs) are deleted once compared. Default OUT_DIR:
# notes/results/compare_sets (quick modes: a temporary directory). Seeds are fixed, so a mode gives the same table
# again on the same code.
#
# Environment: PHOTONSHOOT (the binary, default build/photonshoot), JOBS
# (renders at a time, default 2), PAIRS, TRIALS.
set -euo pipefail
cd "$(dirname "$0")/../.."
mode=${1:-}
BIN=${PHOTONSHOOT:-build/photonshoot}
JOBS=${JOBS:-2}
[ -x "$BIN" ] || { echo "compare_sets.sh: $BIN not found; build first (make build)" >&2; exit 1; }
case "$mode" in
  false-alarms | power | cross-methods) OUT=${2:-notes/results/compare_sets} RUNS=out/compare_sets/$mode ;;
  quick-false-alarms | quick-power)
    if [ -n "${2:-}" ]; then OUT=$2; else OUT=$(mktemp -d); trap 'rm -rf "$OUT"' EXIT; fi
    RUNS=$OUT/runs ;;
  *) echo "usage: $0 false-alarms|power|cross-methods|quick-false-alarms|quick-power [OUT_DIR]" >&2; exit 2 ;;
esac
mkdir -p "$OUT" "$RUNS"
TSV=$OUT/$mode.tsv
printf 'case\ttrial\tk\tp_value\tconsistent\tmean_shift\tmean_shift_se\tz_max\tz_max_at\tspread_a\tspread_b\n' > "$TSV"

cornell=scenes/cornell.gltf
door3=notes/results/scaled-v2/hard_door/door.gltf  # the Door opened 3 degrees (tests/experiments/hard_door.sh)
# Cornell with its lamp 2 % brighter: emissiveStrength 4.25 -> 4.335.
lamp=$RUNS/cornell_lamp102.gltf
sed 's/"emissiveStrength": 4.25/"emissiveStrength": 4.335/' "$cornell" > "$lamp"
grep -q '"emissiveStrength": 4.335' "$lamp" || { echo "compare_sets.sh: $cornell: no emissiveStrength 4.25 to scale" >&2; exit 1; }

# K runs of one procedure: render SCENE with FLAGS at seeds FIRST..FIRST+K-1
# into RUNS/TAG_SEED.exr, JOBS at a time (a run already there is kept).
#   render_set TAG SCENE FIRST K FLAG...
render_set() {
  local tag=$1 scene=$2 first=$3 k=$4 s
  shift 4
  for ((s = first; s < first + k; s++)); do printf '%s\n' "$RUNS/${tag}_$s.exr $scene $s $*"; done |
    xargs -P "$JOBS" -L 1 bash -c '
      out=$1 scene=$2 seed=$3; shift 3
      [ -f "$out" ] && exit 0
      "$0" render "$scene" --seed "$seed" --quiet --out "$out" "$@" > "$out.log" 2>&1 ||
        { echo "compare_sets.sh: render failed: $out (see $out.log)" >&2; exit 255; }
      rm -f "$out.log" "${out%.exr}.png"' "$BIN"
}
# The files of TAG at seeds FIRST..FIRST+K-1.
files() { local s; for ((s = $2; s < $2 + $3; s++)); do printf '%s ' "$RUNS/${1}_$s.exr"; done; }
delete_set() { rm -f $(files "$@"); }

# compare the first K runs of two sets, one line into the TSV.
#   compare_sets CASE TRIAL K TAG_A FIRST_A TAG_B FIRST_B
compare_sets() {
  local out
  # shellcheck disable=SC2046  # files is a list of words on purpose
  out=$("$BIN" compare $(files "$4" "$5" "$3") -- $(files "$6" "$7" "$3"))
  # spread_a, spread_b: the standard deviation over a side's runs of the
  # whole-image mean, relative to mean_a (se sqrt(K) / mean_a).
  awk -v c="$1" -v t="$2" -v k="$3" '
    $1 == "p_value:" { p = $2 } $1 == "consistent:" { v = $2 } $1 == "z_max:" { z = $2 }
    $1 == "z_max_at:" { at = substr($0, 11) }
    $1 == "mean_a:" { ma = $2; sa = $4 } $1 == "mean_b:" { sb = $4 } $1 == "mean_shift:" { m = $2; se = $4 }
    END { if (v == "") v = "none"; ra = ma > 0 ? sa * sqrt(k) / ma : 0; rb = ma > 0 ? sb * sqrt(k) / ma : 0
          printf "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\t%.4g\t%.4g\n", c, t, k, p, v, m, se, z, at, ra, rb }' <<< "$out" >> "$TSV"
  [ "$(tail -n 1 "$TSV" | cut -f5)" != none ] || { echo "compare_sets.sh: no verdict:" >&2; echo "$out" >&2; exit 1; }
}

# One trial of two procedures: K runs each (A seeds from FIRST, B after
# them), compared at every size of SIZES (nested: the first k runs of each).
#   trial CASE TRIAL FIRST "SIZES" SCENE_A "FLAGS_A" SCENE_B "FLAGS_B"
trial() {
  local name=$1 t=$2 first=$3 sizes=$4 k=0 size
  for size in $sizes; do k=$size; done
  # shellcheck disable=SC2086  # the flags are lists of words on purpose
  render_set "$name-a" "$5" "$first" "$k" $6
  # shellcheck disable=SC2086
  render_set "$name-b" "$7" $((first + k)) "$k" $8
  for size in $sizes; do compare_sets "$name" "$t" "$size" "$name-a" "$first" "$name-b" $((first + k)); done
  delete_set "$name-a" "$first" "$k"
  delete_set "$name-b" $((first + k)) "$k"
}

# The widest counts low..high with P(X < low) <= tail and P(X > high) <=
# tail for X ~ Binomial(n, p) (tests/binomial_bounds.h); and the 95 %
# Clopper-Pearson interval of x successes in n.
binomial_awk='
function pmf(n, p, k) { return exp(lfact(n) - lfact(k) - lfact(n - k) + k * log(p) + (n - k) * log(1 - p)) }
function lfact(n,   i) { if (!(n in lf)) { lf[0] = 0; for (i = 1; i <= n; i++) lf[i] = lf[i - 1] + log(i) } return lf[n] }  # log n!
function cdf(x, n, p,   s, k) { if (p <= 0) return 1; if (p >= 1) return x >= n; s = 0; for (k = 0; k <= x; k++) s += pmf(n, p, k); return s }
function cp_low(x, n,   lo, hi, mid, i) { if (x == 0) return 0; lo = 0; hi = 1; for (i = 0; i < 60; i++) { mid = (lo + hi) / 2; if (1 - cdf(x - 1, n, mid) < 0.025) lo = mid; else hi = mid } return lo }
function cp_high(x, n,   lo, hi, mid, i) { if (x == n) return 1; lo = 0; hi = 1; for (i = 0; i < 60; i++) { mid = (lo + hi) / 2; if (cdf(x, n, mid) > 0.025) lo = mid; else hi = mid } return hi }
function bound_high(n, p, tail,   k) { for (k = 0; k < n; k++) if (1 - cdf(k, n, p) <= tail) return k; return n }
function bound_low(n, p, tail,   k) { for (k = 0; k <= n; k++) if (cdf(k, n, p) > tail) return k; return n }'

# The table of MODE.tsv: per case and size, trials, share inconsistent
# (95 % interval), share with p < 0.05 and p < 0.5, mean shift over trials.
summarize() {
  awk -F'\t' "$binomial_awk"'
    NR > 1 { key = $1 "\t" $3; if (!(key in n)) order[++keys] = key
             n[key]++; no[key] += $5 == "no"; p05[key] += $4 < 0.05; p50[key] += $4 < 0.5; shift[key] += $6 }
    END {
      print "| case | runs per side | pairs | inconsistent (p < 0.01) | 95 % interval | p < 0.05 | p < 0.5 | mean shift (mean over pairs) |"
      print "|---|---|---|---|---|---|---|---|"
      for (i = 1; i <= keys; i++) {
        key = order[i]; split(key, part, "\t"); m = n[key]
        printf "| %s | %s | %d | %d (%.1f %%) | %.1f-%.1f %% | %.1f %% | %.1f %% | %+.2f %% |\n", part[1], part[2], m, no[key],
               100 * no[key] / m, 100 * cp_low(no[key], m), 100 * cp_high(no[key], m), 100 * p05[key] / m,
               100 * p50[key] / m, 100 * shift[key] / m
      }
    }' "$TSV" > "$OUT/$mode.md"
  cat "$OUT/$mode.md"
}

# The same procedure on both sides, PAIRS pairs per method; seeds distinct
# across pairs and methods.
false_alarms() {
  local pairs=$1 k=$2 w=$3 iterations=$4 photons=$5 m i base=0
  for m in ups rapt ours; do
    for ((i = 1; i <= pairs; i++)); do
      trial "$m" "$i" $((base + (i - 1) * 2 * k + 1)) "$k" \
        "$cornell" "--method $m --width $w --height $w --iterations $iterations --photons $photons" \
        "$cornell" "--method $m --width $w --height $w --iterations $iterations --photons $photons"
    done
    base=$((base + 100000))
  done
}

case "$mode" in
  false-alarms)
    false_alarms "${PAIRS:-200}" 8 32 8 4000
    summarize ;;
  power)
    trials=${TRIALS:-20}
    for ((i = 1; i <= trials; i++)); do
      c32="--method ours --width 32 --height 32"
      trial lamp-8x4000 "$i" $((1000 + 16 * i)) "5 8" "$cornell" "$c32 --iterations 8 --photons 4000" \
        "$lamp" "$c32 --iterations 8 --photons 4000"
      trial lamp-16x20000 "$i" $((2000 + 16 * i)) "5 8" "$cornell" "$c32 --iterations 16 --photons 20000" \
        "$lamp" "$c32 --iterations 16 --photons 20000"
    done
    for ((i = 1; i <= ${TRIALS_PAPER:-8}; i++)); do
      trial ours-paper-64x20000 "$i" $((3000 + 10 * i)) "5" "$cornell" "$c32 --iterations 64 --photons 20000" \
        "$cornell" "$c32 --iterations 64 --photons 20000 --paper"
    done
    for ((i = 1; i <= ${TRIALS_DOOR:-6}; i++)); do
      d="--method rapt --width 80 --height 60 --iterations 400 --photons 3125"
      trial rapt-paper-door3 "$i" $((4000 + 20 * i)) "5 8 10" "$door3" "$d" "$door3" "$d --paper"
    done
    summarize ;;
  cross-methods)
    k=10
    for scene in door darkroom cornell; do
      s="--width 64 --height 48 --iterations 100 --photons 5000"
      render_set "$scene-ups" "scenes/$scene.gltf" 1 $k --method ups $s
      render_set "$scene-ups2" "scenes/$scene.gltf" 11 $k --method ups $s
      render_set "$scene-rapt" "scenes/$scene.gltf" 21 $k --method rapt $s
      render_set "$scene-ours" "scenes/$scene.gltf" 31 $k --method ours $s
      render_set "$scene-ours-paper" "scenes/$scene.gltf" 41 $k --method ours --paper $s
      compare_sets "$scene: ups against ups" 1 $k "$scene-ups" 1 "$scene-ups2" 11
      compare_sets "$scene: rapt against ups" 1 $k "$scene-ups" 1 "$scene-rapt" 21
      compare_sets "$scene: ours against ups" 1 $k "$scene-ups" 1 "$scene-ours" 31
      compare_sets "$scene: ours --paper against ups" 1 $k "$scene-ups" 1 "$scene-ours-paper" 41
      for tag in ups:1 ups2:11 rapt:21 ours:31 ours-paper:41; do delete_set "$scene-${tag%:*}" "${tag#*:}" $k; done
    done
    awk -F'\t' 'NR == 1 { print "| pair (A against B) | runs per side | p_value | consistent | mean shift (B - A) / A | spread of a run, A / B | z_max at |"; print "|---|---|---|---|---|---|---|"; next }
                { printf "| %s | %s | %.3g | %s | %+.2f %% +- %.2f %% | %.2f %% / %.2f %% | %.3g, %s |\n", $1, $3, $4, $5, 100 * $6, 100 * $7, 100 * $10, 100 * $11, $8, $9 }' "$TSV" > "$OUT/$mode.md"
    cat "$OUT/$mode.md" ;;
  quick-false-alarms)
    # 10 pairs of 5 + 5 per method, 16x16, 4 iterations of 1000 photons. K = 5:
    # p takes the values 2j / 252, so P(p < 0.01) = 2/252 and P(p < 0.5) = 124/252.
    false_alarms "${PAIRS:-10}" 5 16 4 1000
    summarize
    awk -F'\t' "$binomial_awk"'
      NR > 1 { n++; no += $5 == "no"; p50 += $4 < 0.5 }
      END {
        high = bound_high(n, 2 / 252, 1e-3); low50 = bound_low(n, 124 / 252, 1e-3); high50 = bound_high(n, 124 / 252, 1e-3)
        printf "compare_sets.sh: %d pairs of one procedure: %d inconsistent (at most %d expected), p < 0.5 in %d (%d-%d expected)\n", n, no, high, p50, low50, high50
        exit !(no <= high && p50 >= low50 && p50 <= high50)
      }' "$TSV" ;;
  quick-power)
    # Each seen at 0.01 in every trial of its settings that was tried (notes/formats.md).
    trial lamp "1" 500 "8" "$cornell" "--method ours --width 16 --height 16 --iterations 16 --photons 16000" \
      "$lamp" "--method ours --width 16 --height 16 --iterations 16 --photons 16000"
    trial ours-paper "1" 600 "5" "$cornell" "--method ours --width 16 --height 16 --iterations 32 --photons 5000" \
      "$cornell" "--method ours --width 16 --height 16 --iterations 32 --photons 5000 --paper"
    # RAPT's running share on Cornell 8x8 with alpha = 0.1 (tests/test_chain_consistency.cpp): +18 %.
    trial rapt-paper "1" 700 "5" "$cornell" "--method rapt --width 8 --height 8 --iterations 240 --photons 500 --alpha 0.1" \
      "$cornell" "--method rapt --width 8 --height 8 --iterations 240 --photons 500 --alpha 0.1 --paper"
    summarize
    awk -F'\t' 'NR > 1 && $5 != "no" { print "compare_sets.sh: " $1 " was not seen: p_value " $4; bad = 1 } END { exit bad }' "$TSV" ;;
esac
