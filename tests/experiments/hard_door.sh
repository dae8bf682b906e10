#!/usr/bin/env bash
# A check of notes/results.md's break-even argument: the same Door with the
# door opened 3 degrees instead of 17, so that UPS's visible share falls to
# the paper's (about 1.4 % under r_vis at 160x120, the paper's 1.2-1.5 %).
# The scaled variant's settings (160x120, 12.5K photons per pass), one seed,
# equal time; the reference a path tracer. The methods: ups, the defaults
# of rapt and ours (ours-mh) and, beside them, the published choices
# (rapt-paper, ours-paper: --paper; notes/metropolis.md).
#
#   tests/experiments/hard_door.sh [OUT_DIR]     (default notes/results/scaled/hard_door)
#
# Environment: BUDGET (seconds per run, default 112.5), SPP (reference,
# default 16384), SEED (default 1), PHOTONSHOOT, GENERATE_SCENES (binaries).
# Running time: the reference (~8 min on one core) beside the five runs one
# after another (5 x BUDGET), so about 10 min with 2 cores. Every run shares
# the machine with the reference only, so the runs' load is alike.
set -euo pipefail
cd "$(dirname "$0")/../.."
BIN=${PHOTONSHOOT:-build/photonshoot}
GEN=${GENERATE_SCENES:-build/generate_scenes}
OUT=${1:-notes/results/scaled/hard_door}
BUDGET=${BUDGET:-112.5}
SPP=${SPP:-16384}
SEED=${SEED:-1}
for b in "$BIN" "$GEN"; do [ -x "$b" ] || { echo "hard_door.sh: $b not found; build first (make build)" >&2; exit 1; }; done
mkdir -p "$OUT"
"$GEN" "$OUT" --door-angle 3 --only door > /dev/null
scene=$OUT/door.gltf
common=(--width 160 --height 120 --exposure -1 --quiet)

"$BIN" render "$scene" --method pt --spp "$SPP" --seed 7 "${common[@]}" --out "$OUT/reference.exr" > "$OUT/reference.log" 2>&1 &
ref_pid=$!
for m in ups rapt rapt-paper ours-mh ours-paper; do
  case $m in
    ups) flags=(--method ups) ;;
    rapt) flags=(--method rapt) ;;
    rapt-paper) flags=(--method rapt --paper) ;;
    ours-mh) flags=(--method ours) ;;
    ours-paper) flags=(--method ours --paper) ;;
  esac
  "$BIN" render "$scene" "${flags[@]}" --photons 12500 --iterations 0 --seconds "$BUDGET" --seed "$SEED" "${common[@]}" \
    --stats "$OUT/$m.json" --out "$OUT/$m.exr" > "$OUT/$m.log" 2>&1
  echo "hard_door.sh: $m done"
done
wait "$ref_pid"

num() { awk -v k="\"$2\":" '$1 == k && $2 !~ /^"/ { v = $2; sub(/,$/, "", v); print v; exit }' "$1"; }
{
  echo "# The Door opened 3 degrees (tests/experiments/hard_door.sh)"
  echo
  echo "160x120, 12.5K photons per pass, $BUDGET s per method, seed $SEED; reference: path tracer, $SPP spp."
  echo "Shares as in table1.md: recorded (all passes) and traced candidates under r_vis (UPS: its own paths)."
  echo
  echo "| method | iterations | RMSE | RMSE vs ups | mean_r (reference $("$BIN" compare "$OUT/reference.exr" "$OUT/reference.exr" | awk '$1 == "mean_r:" { printf "%.4g", $2 }')) | recorded visible | visible under r_vis |"
  echo "|---|---|---|---|---|---|---|"
  ups_rmse=$("$BIN" compare "$OUT/reference.exr" "$OUT/ups.exr" | awk '$1 == "rmse:" { print $2 }')
  for m in ups rapt rapt-paper ours-mh ours-paper; do
    read -r rmse mean < <("$BIN" compare "$OUT/reference.exr" "$OUT/$m.exr" | awk '$1 == "rmse:" { r = $2 } $1 == "mean_r:" { m = $2 } END { print r, m }')
    s=$OUT/$m.json
    if [ "$m" = ups ]; then rvis=$(num "$s" uniform_pass_visible_share_rvis); else rvis=$(num "$s" chain_candidates_visible_share_rvis); fi
    awk -v m="$m" -v it="$(num "$s" iterations)" -v r="$rmse" -v u="$ups_rmse" -v mean="$mean" -v vis="$(num "$s" visible_share)" -v rv="$rvis" \
      'BEGIN { printf "| %s | %d | %.4g | %.2f | %.4g | %.1f %% | %.1f %% |\n", m, it, r, r / u, mean, 100 * vis, 100 * rv }'
  done
} > "$OUT/results.md"
cat "$OUT/results.md"
