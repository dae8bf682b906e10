# The runs of the experiment scripts, one source (sourced by
# run_experiments.sh, sweep.sh and hard_door.sh): the variants' settings,
# the flags of each method, one run that is kept once finished (so an
# interrupted script resumes where it stopped) and running a list of runs
# JOBS at a time. Needs BIN (the photonshoot binary) and JOBS.

# Every method of the experiments, in table order: the defaults (which
# converge) beside the published choices (--paper; notes/metropolis.md),
# and the path tracer, at its time budget in rounds of one path per pixel.
ALL_METHODS="ups rapt rapt-paper ours-paper ours-mh pt"

# scene width height photons exposure budgets (seconds, before TIME_SCALE)
variant_scenes() {
  case "$1" in
    quick) printf '%s\n' "door 80 60 20000 -1 2,8" "darkroom 80 60 10000 -1 8" "cornell 64 64 5000 0 4" ;;
    scaled) printf '%s\n' "door 160 120 12500 -1 37.5,225" "darkroom 160 120 6250 -1 225" "cornell 128 128 3125 0 112.5" ;;
    full) printf '%s\n' "door 640 480 200000 -1 600,3600" "darkroom 640 480 100000 -1 3600" "cornell 512 512 50000 0 1800" ;;
  esac
}
# Where a variant's runs and tables go by default: scaled into scaled-v2,
# the second run (issue 15, on the consistent defaults); notes/results/scaled
# keeps the first run (issue 5), made by older code, which a resumed run
# must not mix with (a kept run is not re-made when the code changes).
variant_results_dir() { if [ "$1" = scaled ]; then echo notes/results/scaled-v2; else echo "notes/results/$1"; fi; }
# Where the settings sweep and the hard door at the best settings go by
# default: scaled into scaled-v3 (issue 27: every cell run again with one
# frozen binary; scaled-v2's sweep was made by an older, slower one, and
# cells of two binaries must not be mixed).
sweep_results_dir() { if [ "$1" = scaled ]; then echo notes/results/scaled-v3; else echo "notes/results/$1"; fi; }
variant_seeds() { if [ "$1" = quick ]; then echo "1 2"; else echo "1 2 3"; fi; }

method_flags() {
  case "$1" in
    ups) echo "--method ups" ;;
    rapt) echo "--method rapt" ;;
    rapt-paper) echo "--method rapt --paper" ;;
    ours-paper) echo "--method ours --paper" ;;
    ours-mh) echo "--method ours" ;;
    pt) echo "--method pt --spp 1" ;;
    *) echo "runs_lib.sh: unknown method '$1' (methods: $ALL_METHODS)" >&2; return 2 ;;
  esac
}

# The words of $2 that are in $1 too, in $1's order (a subset of a list).
in_list() { local w; for w in $2; do [ "$w" = "$1" ] && return 0; done; return 1; }
# $1 then the words of $2 not in it.
union_list() { local out=$1 w; for w in $2; do in_list "$w" "$out" || out="$out $w"; done; echo "$out"; }

# The binary as command.txt and the run records name it: its path when
# relative (to the checkout), its file name when absolute, since no tracked
# file may name a path of this machine (tests/standalone_check.sh);
# DIR/binary.txt (check_binary) says which binary it was.
bin_name() { case "$1" in /*) basename "$1" ;; *) echo "$1" ;; esac; }

# One binary per results folder: DIR/binary.txt records the binary that
# made the folder's runs (its name, md5, date and PHOTONSHOOT_SOURCE, the
# source it was built from, when given), written by the first run; another
# binary is refused (exit 2): a kept run is never made again, so two
# binaries' runs would mix in one table.
#   check_binary DIR
check_binary() {
  local f=$1/binary.txt sum
  sum=$(md5sum < "$BIN" | cut -d' ' -f1)
  if [ -f "$f" ]; then
    [ "$(txt_value "$f" md5)" = "$sum" ] || {
      echo "runs_lib.sh: $BIN (md5 $sum) is not the binary that made the runs of $1 ($(txt_value "$f" binary), md5 $(txt_value "$f" md5), in $f): give that one as PHOTONSHOOT, or another RESULTS_DIR" >&2
      return 2
    }
  else
    mkdir -p "$1"
    printf 'binary: %s\nmd5: %s\nmodified: %s\nsource: %s\n' "$(bin_name "$BIN")" "$sum" "$(date -u -r "$BIN" '+%Y-%m-%dT%H:%MZ')" \
      "${PHOTONSHOOT_SOURCE:-not recorded (set PHOTONSHOOT_SOURCE, e.g. the commit it was built from)}" > "$f.tmp"
    mv "$f.tmp" "$f"
  fi
}

# CPU seconds (user + system) of this shell's finished children, from the
# output of the builtin times (run in this shell, not in $(...): a subshell
# has children of its own).
children_cpu_seconds() {
  awk 'NR == 2 { s = 0; for (i = 1; i <= 2; i++) { split($i, p, "m"); sub(/s$/, "", p[2]); s += 60 * p[1] + p[2] } printf "%.3f\n", s }' "$1"
}

txt_value() { awk -v k="$2:" '$1 == k { print $2; exit }' "$1" 2>/dev/null; }
json_number() { awk -v k="\"$2\":" '$1 == k && $2 !~ /^"/ { v = $2; sub(/,$/, "", v); print v; exit }' "$1"; }  # numbers only: the parameters block holds the same names as text

# One run into DIR, kept when DIR/final.csv exists (the mark of a finished
# run) and DIR/command.txt holds this very command line, the binary as
# bin_name says (so a run of other settings, or of a script before
# command.txt, is made again); any other run there is started over. Code
# changes are not seen: delete the runs/ folder to start over after them
# (check_binary refuses another binary in a folder that records one).
#   run_one DIR SCENE_FILE REF W H PHOTONS EXPOSURE BUDGET METHOD SEED DUMP [FLAG ...]
# FLAGs go to render after the method's own (e.g. --radius R). pt reads
# neither --photons nor --iterations nor --dump. RUN_ITERATIONS (default 0:
# until the budget) sets --iterations; with BUDGET 0 a run is a fixed number
# of iterations. KEEP_CHECKPOINTS=1 keeps every checkpoint's EXR,
# KEEP_ITERATIONS (e.g. "64 256") only those. DIR/cpu_seconds.txt: the
# render's CPU seconds (user + system), which a loaded machine inflates
# less than its wall clock.
run_one() {
  local dir=$1 scene=$2 ref=$3 w=$4 h=$5 photons=$6 exposure=$7 budget=$8 method=$9 seed=${10} dump=${11}
  shift 11
  local extra=("$@") cmd text t0 rmse relmse iters paths secs last cpu0 f i
  if [ "$method" != pt ]; then
    extra=(--photons "$photons" --iterations "${RUN_ITERATIONS:-0}" "${extra[@]}")
    [ "$dump" = 1 ] && extra+=(--dump "$dir/dump")
  fi
  # shellcheck disable=SC2046  # method_flags is a list of words on purpose
  cmd=("$BIN" render "$scene" $(method_flags "$method") --width "$w" --height "$h" --seconds "$budget" --seed "$seed"
       --exposure "$exposure" --reference "$ref" --stats "$dir/stats.json" --out "$dir/render.exr" --quiet "${extra[@]}")
  text="$(bin_name "$BIN") ${cmd[*]:1}"
  if [ -f "$dir/final.csv" ] && [ "$(cat "$dir/command.txt" 2>/dev/null)" = "$text" ]; then echo "  kept   $dir"; return 0; fi
  rm -rf "$dir"; mkdir -p "$dir"
  echo "$text" > "$dir/command.txt"
  t0=$(date +%s)
  times > "$dir/times.txt"
  "${cmd[@]}" > "$dir/log.txt" 2>&1 || { echo "runs_lib.sh: run failed: $dir (see $dir/log.txt)" >&2; return 1; }
  cpu0=$(children_cpu_seconds "$dir/times.txt")
  times > "$dir/times.txt"
  awk -v a="$cpu0" -v b="$(children_cpu_seconds "$dir/times.txt")" 'BEGIN { printf "%.3f\n", b - a }' > "$dir/cpu_seconds.txt"
  rm -f "$dir/times.txt"
  # The image at the budget: its error as one more row, if the last
  # iteration was not a checkpoint already. Its render seconds are the sum
  # of the phases (the convergence CSV's seconds also leave the checkpoint
  # evaluation out); pt's convergence CSV always ends at its last round.
  read -r rmse relmse < <("$BIN" compare "$ref" "$dir/render.exr" | awk '$1 == "rmse:" { r = $2 } $1 == "relmse:" { m = $2 } END { print r, m }')
  iters=$(json_number "$dir/stats.json" iterations)
  paths=$(json_number "$dir/stats.json" photon_paths); paths=${paths:-0}
  secs=$(awk -F': ' '/"(eye_pass|kdtree|photon_pass|statistics|map)_seconds"/ { v = $2; sub(/,$/, "", v); s += v } END { printf "%.6f", s }' "$dir/stats.json")
  last=$(tail -n 1 "$dir/render.convergence.csv" | cut -d, -f1)
  {
    echo "iteration,photon_paths,render_seconds,rmse,relmse"
    [ "$last" = "$iters" ] || echo "$iters,$paths,$secs,$rmse,$relmse"
  } > "$dir/final.csv.tmp"
  mv "$dir/final.csv.tmp" "$dir/final.csv"
  if [ "${KEEP_CHECKPOINTS:-0}" != 1 ]; then
    for f in "$dir"/render.iter*.exr; do
      [ -e "$f" ] || continue
      i=${f##*.iter}; i=$((10#${i%.exr}))
      in_list "$i" "${KEEP_ITERATIONS:-}" || rm -f "$f"
    done
  fi
  rm -f "$dir/dump/hit_points.csv"  # 40 MB at 640x480; the pipeline does not use it
  echo "  done   $dir ($iters iterations, rmse $rmse, $(( $(date +%s) - t0 )) s)"
}

# The default R_0 (four pixel footprints) of SCENE_FILE at W x H, in metres:
# one eye pass and one photon, kept in CACHE (made once).
#   default_r0 SCENE_FILE W H CACHE
default_r0() {
  local scene=$1 w=$2 h=$3 f=$4 tmp
  if [ ! -s "$f" ]; then
    tmp=$(mktemp -d)
    "$BIN" render "$scene" --method ups --photons 1 --iterations 1 --width "$w" --height "$h" --quiet \
      --stats "$tmp/s.json" --out "$tmp/r.exr" > /dev/null
    mkdir -p "$(dirname "$f")"
    json_number "$tmp/s.json" initial_radius > "$f.tmp" && mv "$f.tmp" "$f"
    rm -rf "$tmp"
  fi
  cat "$f"
}
# R_0 at FOOTPRINTS pixel footprints, from the default R0 (four of them).
footprint_radius() { awk -v r="$1" -v k="$2" 'BEGIN { printf "%.9g", r * k / 4 }'; }

# The machine time of runs still to do: "runs seconds" of the job lines on
# stdin (one run_one argument list per line, DIR first, BUDGET 8th), the
# finished ones (final.csv and command.txt) left out.
pending_seconds() { local dir rest; while read -r dir rest; do [ -f "$dir/final.csv" ] && [ -f "$dir/command.txt" ] || echo "$rest"; done | awk '{ n++; s += $7 } END { printf "%d %.0f\n", n, s }'; }
# "about H h M min" of machine time S at JOBS runs at once.
machine_time() { awk -v s="$1" -v j="$JOBS" 'BEGIN { printf "%.2f h of machine time, about %d min wall clock with JOBS=%d", s / 3600, s / j / 60 + 0.5, j }'; }

# Runs the job lines of stdin (run_one's arguments, space-separated: no
# spaces in paths) JOBS at a time; fails when one of them failed.
run_jobs() {
  local lines=() j running=0 n=0 failed=0
  mapfile -t lines
  for j in "${lines[@]}"; do
    n=$((n + 1))
    read -r -a job <<<"$j"
    echo "  [$n/${#lines[@]}] ${job[0]##*/}"
    run_one "${job[@]}" &
    running=$((running + 1))
    if [ "$running" -ge "$JOBS" ]; then wait -n || failed=$((failed + 1)); running=$((running - 1)); fi
  done
  while [ "$running" -gt 0 ]; do wait -n || failed=$((failed + 1)); running=$((running - 1)); done
  [ "$failed" = 0 ] || { echo "runs_lib.sh: $failed runs failed" >&2; return 1; }
}

# The reference of each scene into the caller's associative array REF:
# REF_DIR's when its resolution matches, else (variant quick only) one
# rendered into QUICK_DIR (make_references.sh --profile quick, ~2 min).
#   find_references VARIANT REF_DIR QUICK_DIR "SCENE LINES"
find_references() {
  local variant=$1 ref_dir=$2 quick_dir=$3 scenes=$4 scene w h txt need_quick=()
  while read -r scene w h _; do
    txt=$ref_dir/reference_$scene.txt
    if [ -f "$ref_dir/reference_$scene.exr" ] && [ "$(txt_value "$txt" width)" = "$w" ] && [ "$(txt_value "$txt" height)" = "$h" ]; then
      REF[$scene]=$ref_dir/reference_$scene.exr
    elif [ "$variant" = quick ]; then
      REF[$scene]=$quick_dir/reference_$scene.exr
      { [ -f "${REF[$scene]}" ] && [ "$(txt_value "$quick_dir/reference_$scene.txt" width)" = "$w" ] &&
        [ "$(txt_value "$quick_dir/reference_$scene.txt" height)" = "$h" ]; } || need_quick+=("$scene")
    else
      echo "runs_lib.sh: $ref_dir/reference_$scene.exr at ${w}x${h} is missing; run 'make references$( [ "$variant" = scaled ] && echo -scaled)' first" >&2
      return 1
    fi
  done <<<"$scenes"
  if [ ${#need_quick[@]} -gt 0 ]; then
    mkdir -p "$quick_dir"
    bash tests/experiments/make_references.sh --profile quick --out-dir "$quick_dir" --jobs "$JOBS" "${need_quick[@]}"
  fi
}
