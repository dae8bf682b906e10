#!/usr/bin/env bash
# make references: the reference image of each scene for the experiments
# (issue #5, item 1), written as DIR/reference_<scene>.exr (+ .png preview)
# and DIR/reference_<scene>.txt (key: value lines: the method, the command
# line, the resolution, the run time, an estimate of the reference's own
# noise, and whether the EXR carries a per-pixel standard error). DIR is
# scenes/ unless --out-dir says otherwise.
#
# The path-traced references carry the standard error of every pixel's mean
# as the EXR layer sigma (16 batches of the paths; notes/formats.md), so
# `photonshoot compare reference_<scene>.exr YOURS.exr` gives a noise-aware
# verdict. The UPS reference (darkroom) has none: SPPM pixels share their
# photons, so no per-pixel estimate would be independent across pixels.
#
#   tests/experiments/make_references.sh [--profile full|quick] [--out-dir DIR]
#                                        [--scale F] [--jobs N] [scene ...]
#
# Which renderer per scene, and why (measured on this 2-core machine,
# 640x480, one core; notes/results.md has the numbers):
#   cornell   path tracer. It converges: 32 spp give a per-run RMSE of 0.027,
#             so 32768 spp leave about 0.0008, far below any SPPM run's error.
#             The caustic through the glass ball is its noisiest part.
#   door      path tracer, not UPS. It is slow here (per-run RMSE 1.0 at
#             32 spp, 0.4 s per spp), but unbiased and with no structure in
#             common with the photon methods. At 65536 spp (~7 h) its noise
#             is about 0.022 (1/sqrt(spp)); UPS would reach about 0.025 in
#             8 h (0.21 after 30 s, 0.14 after 120 s: t^-0.31) and add its
#             own bias (the blur of the slit's light edge) on top.
#   darkroom  long UPS: the path tracer is hopeless (per-run RMSE 11 at 2 spp:
#             the light is behind a hole in a box, no shadow ray finds it);
#             UPS gives 0.10 after 30 s; 8 hours leave about 0.013 of noise
#             (t^-0.3), plus the bias of its final radius (the paper used
#             12 h of PPM).
#
# Expected running time (profile full, one core per reference; --jobs 2 runs
# two at once): cornell 512x512 pt 32768 spp ~2.5 h, door 640x480 pt 65536 spp
# ~7 h, darkroom 640x480 UPS 8 h; about 10 h wall clock with --jobs 2.
# Profile scaled (the experiments' scaled variant: 160x120, Cornell 128x128,
# a sixteenth of the photons per pass): cornell pt 16384 spp ~6.5 min, door
# pt 65536 spp ~32 min, darkroom UPS 1500 s; about 32 min with --jobs 2
# (run it as: make references-scaled; it writes scenes/reference-scaled/).
# Profile quick (the experiments' quick variant, 80x60 and 64x64): ~2 min.
# --scale F multiplies every spp count and time budget (0.001: a check that
# the script works in a minute; the noise estimates then say so).
set -euo pipefail
cd "$(dirname "$0")/../.."

profile=full
out_dir=scenes
scale=1
jobs=${JOBS:-2}
scenes=()
while [ $# -gt 0 ]; do
  case "$1" in
    --profile) profile=$2; shift 2 ;;
    --out-dir) out_dir=$2; shift 2 ;;
    --scale) scale=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d'; exit 0 ;;
    -*) echo "make_references.sh: unknown option $1" >&2; exit 2 ;;
    *) scenes+=("$1"); shift ;;
  esac
done
[ ${#scenes[@]} -gt 0 ] || scenes=(cornell door darkroom)
BIN=${PHOTONSHOOT:-build/photonshoot}
[ -x "$BIN" ] || { echo "make_references.sh: $BIN not found; build first (make build)" >&2; exit 1; }

# One line per scene: method width height amount exposure, where amount is
# spp (pt) or seconds (ups, with the paper's photons per pass).
settings() {
  case "$profile:$1" in
    full:cornell)   echo "pt 512 512 32768 0" ;;
    full:door)      echo "pt 640 480 65536 -1" ;;
    full:darkroom)  echo "ups 640 480 28800 -1" ;;
    scaled:cornell) echo "pt 128 128 16384 0" ;;
    scaled:door)    echo "pt 160 120 65536 -1" ;;
    scaled:darkroom) echo "ups 160 120 1500 -1" ;;
    quick:cornell)  echo "pt 64 64 8192 0" ;;
    quick:door)     echo "pt 80 60 16384 -1" ;;
    quick:darkroom) echo "ups 80 60 40 -1" ;;
    *) echo "make_references.sh: no settings for profile '$profile', scene '$1'" >&2; return 2 ;;
  esac
}
# The paper's photons per pass; profile scaled has a sixteenth of its pixels
# and so a sixteenth of its photons (run_experiments.sh, variant scaled).
photons_of() {
  local d=1; [ "$profile" = scaled ] && d=16
  case "$1" in door) echo $((200000 / d)) ;; darkroom) echo $((100000 / d)) ;; cornell) echo $((50000 / d)) ;; esac
}
scaled() { awk -v a="$1" -v s="$scale" -v min="$2" 'BEGIN { v = a * s; if (v < min) v = min; printf "%d", v + 0.5 }'; }

# The reference's own noise, from two short independent runs at the same
# resolution: their RMSE / sqrt(2) is one run's noise, extrapolated to the
# reference's length as 1/sqrt(spp) (pt, unbiased) or t^-0.3 (UPS: the
# variance of SPPM with Eq. (13) falls as N^-alpha, alpha = 0.7, so the
# noise as t^-0.35 in theory; the Door measured t^-0.31 between 30 s and
# 120 s, and the rounder, slower rate is the cautious one. A model, not a
# measurement, and the bias is not in it).
noise_estimate() {  # scene method w h amount -> prints "rmse_at_probe probe_amount estimate"
  local scene=$1 method=$2 w=$3 h=$4 amount=$5 probe tmp a
  tmp=$(mktemp -d)
  if [ "$method" = pt ]; then probe=$(( amount < 32 ? amount : 32 )); else probe=$(awk -v a="$amount" 'BEGIN { p = a / 100; if (p < 2) p = 2; if (p > 30) p = 30; printf "%d", p }'); fi
  for seed in 1001 1002; do
    if [ "$method" = pt ]; then
      "$BIN" render "scenes/$scene.gltf" --method pt --spp "$probe" --width "$w" --height "$h" --seed $seed --quiet --out "$tmp/p$seed.exr" >/dev/null
    else
      "$BIN" render "scenes/$scene.gltf" --method ups --photons "$(photons_of "$scene")" --iterations 0 --seconds "$probe" \
        --width "$w" --height "$h" --seed $seed --quiet --out "$tmp/p$seed.exr" >/dev/null
    fi
  done
  a=$("$BIN" compare "$tmp/p1001.exr" "$tmp/p1002.exr" | awk '$1 == "rmse:" { print $2 }')
  rm -rf "$tmp"
  awk -v r="$a" -v p="$probe" -v n="$amount" -v m="$method" 'BEGIN {
    one = r / sqrt(2); e = (m == "pt") ? one * sqrt(p / n) : one * exp(-0.3 * log(n / p));
    printf "%.6g %s %.3g\n", one, p, e }'
}

make_one() {
  local scene=$1 method w h amount exposure out start seconds cmd est
  read -r method w h amount exposure < <(settings "$scene")
  out="$out_dir/reference_$scene.exr"
  if [ "$method" = pt ]; then
    amount=$(scaled "$amount" 1)
    cmd=("$BIN" render "scenes/$scene.gltf" --method pt --spp "$amount" --width "$w" --height "$h" --seed 7 --exposure "$exposure" --quiet --out "$out")
  else
    amount=$(scaled "$amount" 1)
    cmd=("$BIN" render "scenes/$scene.gltf" --method ups --photons "$(photons_of "$scene")" --iterations 0 --seconds "$amount" \
         --width "$w" --height "$h" --seed 7 --exposure "$exposure" --quiet --out "$out")
  fi
  echo "reference $scene: $method ${w}x${h}, $( [ "$method" = pt ] && echo "$amount spp" || echo "$amount s" ) -> $out"
  start=$(date +%s.%N)
  "${cmd[@]}" >/dev/null
  seconds=$(awk -v a="$start" -v b="$(date +%s.%N)" 'BEGIN { printf "%.1f", b - a }')
  est=$(noise_estimate "$scene" "$method" "$w" "$h" "$amount")
  {
    echo "scene: $scene"
    echo "method: $method"
    echo "width: $w"
    echo "height: $h"
    if [ "$method" = pt ]; then echo "spp: $amount"; else echo "photons_per_pass: $(photons_of "$scene")"; echo "budget_seconds: $amount"; fi
    echo "command: ${cmd[*]}"
    echo "wall_seconds: $seconds"
    echo "profile: $profile"
    echo "scale: $scale"
    read -r one probe e <<<"$est"
    if [ "$method" = pt ]; then
      echo "noise_probe: rmse of one $probe-spp run $one (two seeds, rmse / sqrt 2)"
      echo "noise_estimate_rmse: $e (probe scaled by 1/sqrt(spp))"
    else
      echo "noise_probe: rmse of one ${probe}-s UPS run $one (two seeds, rmse / sqrt 2)"
      echo "noise_estimate_rmse: $e (probe scaled by t^-0.3; a model; bias not included)"
    fi
    if [ "$method" = pt ]; then
      echo "sigma: EXR layer sigma, the standard error of each pixel's mean from $(awk -v n="$amount" 'BEGIN { print (n < 16 ? n : 16) }') batches of its paths"
    else
      echo "sigma: none (SPPM: compare it with a UPS run of the same settings and another seed)"
    fi
    echo "machine: $(nproc) cores, $(uname -m)"
  } > "$out_dir/reference_$scene.txt"
  echo "reference $scene: done in $seconds s; noise estimate $(awk '{ print $3 }' <<<"$est")"
}

mkdir -p "$out_dir"
running=0
for scene in "${scenes[@]}"; do
  settings "$scene" >/dev/null
  make_one "$scene" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then wait -n; running=$((running - 1)); fi
done
status=0
while [ "$running" -gt 0 ]; do wait -n || status=1; running=$((running - 1)); done
exit $status
