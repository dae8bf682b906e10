#!/usr/bin/env bash
# The figures of one experiment run, from the first seed of each method
# (ImageMagick's convert and montage):
#
#   tests/experiments/make_figures.sh notes/results/<variant>
#
# DIR/figures/
#   <scene>_<budget>s_equal_time.png    the reference and every method at the
#       same render time, side by side, each with two close-ups (yellow
#       boxes) below it, labelled with its RMSE: the paper's Fig. 3 (a, b),
#       4 (a) and 5
#   <scene>_<budget>s_photon_distribution.png  photons recorded per pixel
#       over the whole run, per method (Fig. 3 (c)). Each map is coloured
#       from its own minimum to its maximum (the CLI's dump), so the colours
#       do not compare across methods: the label gives each one's mean
#       photons per pixel, which does
#   <scene>_importance_maps.png         the paper's method's maps (Fig. 2):
#       visual importance raw and clamped + filtered, photon density raw and
#       filtered, scale map, scalar importance map
# The close-up boxes are fixed per scene, as fractions of the image, so they
# fall on the same content at any resolution.
set -euo pipefail
dir=${1:?usage: make_figures.sh notes/results/<variant>}
command -v montage >/dev/null || { echo "make_figures.sh: ImageMagick not found (Debian package imagemagick; make experiments installs it)" >&2; exit 1; }
BIN=${PHOTONSHOOT:-build/photonshoot}
fig=$dir/figures
mkdir -p "$fig"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
methods="ups rapt rapt-paper ours-paper ours-mh pt"
font=()
convert -list font 2>/dev/null | grep -q "Font: DejaVu-Sans$" && font=(-font DejaVu-Sans)
DW=400  # display width of one column

# Close-ups: two square boxes per scene, left one first, centre (x, y) as
# fractions of the width and height, side as a fraction of the width.
closeups() {
  case "$1" in
    door)     echo "0.15 0.40 0.22  0.55 0.45 0.22" ;;      # the left wall; door slab and slit edge
    darkroom) echo "0.45 0.75 0.22  0.70 0.45 0.22" ;;      # the chest; the cabinet and back corner
    cornell)  echo "0.30 0.80 0.28  0.72 0.75 0.28" ;;      # glass ball and caustic; the short block
    *)        echo "0.30 0.50 0.25  0.70 0.50 0.25" ;;
  esac
}
# box W H cx cy side -> "w x y" in pixels, clamped inside the image
box() {
  awk -v W="$1" -v H="$2" -v cx="$3" -v cy="$4" -v s="$5" 'BEGIN {
    w = int(s * W + 0.5); if (w > H) w = H; if (w < 1) w = 1
    x = int(cx * W - w / 2 + 0.5); y = int(cy * H - w / 2 + 0.5)
    if (x < 0) x = 0; if (y < 0) y = 0; if (x + w > W) x = W - w; if (y + w > H) y = H - w
    print w, x, y }'
}
rmse_of() { "$BIN" compare "$1" "$2" | awk '$1 == "rmse:" { printf "%.4g", $2 }'; }
mean_of() { "$BIN" compare "$1" "$1" | awk '$1 == "mean_r:" { printf "%.4g", $2 }'; }

# One column: the image scaled to DW with the boxes drawn, the two close-ups
# (nearest-neighbour, so pixels stay pixels) side by side below it.
column_image() {  # png W H scene out
  local png=$1 W=$2 H=$3 scene=$4 out=$5 a b wa xa ya wb xb yb k half
  read -r a1 a2 a3 b1 b2 b3 <<<"$(closeups "$scene")"
  read -r wa xa ya <<<"$(box "$W" "$H" "$a1" "$a2" "$a3")"
  read -r wb xb yb <<<"$(box "$W" "$H" "$b1" "$b2" "$b3")"
  k=$(awk -v d="$DW" -v w="$W" 'BEGIN { print d / w }')
  half=$((DW / 2))
  a=$(awk -v k="$k" -v w="$wa" -v x="$xa" -v y="$ya" 'BEGIN { printf "rectangle %d,%d %d,%d", x * k, y * k, (x + w) * k - 1, (y + w) * k - 1 }')
  b=$(awk -v k="$k" -v w="$wb" -v x="$xb" -v y="$yb" 'BEGIN { printf "rectangle %d,%d %d,%d", x * k, y * k, (x + w) * k - 1, (y + w) * k - 1 }')
  convert \( "$png" -filter point -resize "${DW}x" -fill none -stroke yellow -strokewidth 2 -draw "$a" -draw "$b" \) \
    \( \( "$png" -crop "${wa}x${wa}+${xa}+${ya}" +repage -filter point -resize "${half}x${half}!" \) \
       \( "$png" -crop "${wb}x${wb}+${xb}+${yb}" +repage -filter point -resize "${half}x${half}!" \) +append \) \
    -append "$out"
}

tail -n +2 "$dir/manifest.tsv" | awk -F'\t' '!seen[$1 FS $2]++ { print $1 "\t" $2 "\t" $5 "\t" $6 "\t" $9 }' |
while IFS=$'\t' read -r scene budget W H ref; do
  first_seed=$(awk -F'\t' -v s="$scene" -v b="$budget" '$1 == s && $2 == b { print $4; exit }' "$dir/manifest.tsv")
  run() { echo "$dir/runs/${scene}_${budget}s_$1_s$first_seed"; }

  # Equal time, with close-ups.
  args=()
  column_image "${ref%.exr}.png" "$W" "$H" "$scene" "$tmp/ref.png"
  args+=(-label "reference" "$tmp/ref.png")
  for m in $methods; do
    r=$(run "$m")
    [ -f "$r/render.png" ] || continue
    column_image "$r/render.png" "$W" "$H" "$scene" "$tmp/$m.png"
    args+=(-label "$m, RMSE $(rmse_of "$ref" "$r/render.exr")" "$tmp/$m.png")
  done
  montage "${font[@]}" -pointsize 16 "${args[@]}" -tile x1 -geometry +4+4 -background white \
    -title "$scene, ${W}x${H}, $budget s each (seed $first_seed)" "$fig/${scene}_${budget}s_equal_time.png"
  echo "make_figures.sh: wrote $fig/${scene}_${budget}s_equal_time.png"

  # Photon distribution (Fig. 3 (c)).
  args=()
  for m in $methods; do
    d=$(run "$m")/dump
    [ -f "$d/photon_distribution.png" ] || continue
    convert "$d/photon_distribution.png" -filter point -resize "${DW}x" "$tmp/pd_$m.png"
    args+=(-label "$m: mean $(mean_of "$d/photon_distribution.exr") photons/pixel" "$tmp/pd_$m.png")
  done
  if [ ${#args[@]} -gt 0 ]; then
    montage "${font[@]}" -pointsize 16 "${args[@]}" -tile x1 -geometry +4+4 -background white \
      -title "$scene: photons recorded per pixel after $budget s (each map coloured from its own min to max)" \
      "$fig/${scene}_${budget}s_photon_distribution.png"
    echo "make_figures.sh: wrote $fig/${scene}_${budget}s_photon_distribution.png"
  fi
done

# Importance maps (Fig. 2): the paper's method with its exchange, first
# seed, longest budget of each scene.
tail -n +2 "$dir/manifest.tsv" | awk -F'\t' '$3 == "ours-paper" { if (!($1 in b) || $2 + 0 > b[$1]) { b[$1] = $2 + 0; d[$1] = $10; s[$1] = $4 } else if ($2 + 0 == b[$1] && $4 + 0 < s[$1]) { d[$1] = $10; s[$1] = $4 } }
  END { for (k in b) print k "\t" d[k] }' | sort |
while IFS=$'\t' read -r scene rundir; do
  d=$rundir/dump
  [ -f "$d/scalar.png" ] || continue
  args=()
  for pair in "visual_raw:(a) visual importance, raw" "visual:(b) clamped 10-85 %%, median" "density_raw:photon density, raw" \
              "density:(c) density^0.7, median" "scale:(d) scale map, Eq. (9)" "scalar:(e) scalar importance, Eq. (10)"; do
    name=${pair%%:*}
    [ -f "$d/$name.png" ] || continue
    convert "$d/$name.png" -filter point -resize "${DW}x" "$tmp/map_$name.png"
    args+=(-label "${pair#*:}" "$tmp/map_$name.png")
  done
  montage "${font[@]}" -pointsize 16 "${args[@]}" -tile 3x -geometry +4+4 -background white \
    -title "$scene: the paper's maps (Fig. 2), viridis from each map's min to max" "$fig/${scene}_importance_maps.png"
  echo "make_figures.sh: wrote $fig/${scene}_importance_maps.png"
done
