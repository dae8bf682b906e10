#!/usr/bin/env bash
# Every include runs downward (notes/design.md, "Layers"): each
# #include "..." of a file under src/ names a file of src/ in the same
# folder or in a folder of a lower layer. Folders of one layer are peers
# and include none of each other. The layers are read from the table in
# notes/design.md, so the notes and this check cannot disagree; every
# folder of src/ must be in it. No exceptions. Prints one line per include
# that runs against the order (file:line, the include, why) and exits 1.
#   bash tests/include_order.sh [SOURCE_DIR]
set -euo pipefail
cd "${1:-$(dirname "$0")/..}"
design=notes/design.md
[ -f "$design" ] || { echo "include_order.sh: $design: cannot open file" >&2; exit 2; }

# folder -> layer, from the rows "| N | `a`, `b` | ..." of the section "## Layers".
declare -A layer=()
errors=0
fail() {
  echo "$1"
  errors=$((errors + 1))
}
# folder=the folder of path $1 relative to src/ ("." for a file of src/ itself).
folder_of() {
  case $1 in
    */*) folder=${1%/*} ;;
    *) folder=. ;;
  esac
}
while read -r folder n; do
  [ -z "${layer[$folder]+set}" ] || fail "$design: folder $folder is in two layers"
  layer[$folder]=$n
done < <(awk '
  /^## / { section = ($0 ~ /^## Layers/) }
  section && /^\| *[0-9]+ *\|/ {
    split($0, column, "|")
    rest = column[3]
    while (match(rest, /`[^`]+`/)) {
      print substr(rest, RSTART + 1, RLENGTH - 2), column[2] + 0
      rest = substr(rest, RSTART + RLENGTH)
    }
  }' "$design")
if [ "${#layer[@]}" -eq 0 ]; then
  echo "include_order.sh: $design: no layer table (rows \"| N | \`folder\` |\" under \"## Layers\")" >&2
  exit 2
fi

# Every folder of src/ holding a file has a layer, and every folder named exists.
mapfile -t files < <(find src -type f | LC_ALL=C sort)
declare -A present=()
for f in "${files[@]}"; do
  folder_of "${f#src/}"
  present[$folder]=1
  [ -n "${layer[$folder]+set}" ] || fail "$f: folder $folder has no layer in $design"
done
for folder in "${!layer[@]}"; do
  [ -n "${present[$folder]+set}" ] || fail "$design: layer table names $folder, which is no folder of src/"
done

includes=0
for f in "${files[@]}"; do
  folder_of "${f#src/}"
  from=$folder
  from_layer=${layer[$from]:-}
  [ -n "$from_layer" ] || continue  # already reported above
  while IFS=: read -r line target; do
    includes=$((includes + 1))
    if [ ! -f "src/$target" ]; then
      fail "$f:$line: #include \"$target\": not a file of src/, so it has no layer"
      continue
    fi
    folder_of "$target"
    to=$folder
    [ "$to" = "$from" ] && continue
    to_layer=${layer[$to]:-}
    [ -n "$to_layer" ] || continue  # its folder is reported above
    if [ "$to_layer" -gt "$from_layer" ]; then
      fail "$f:$line: #include \"$target\" runs upward: $to (layer $to_layer) is above $from (layer $from_layer)"
    elif [ "$to_layer" -eq "$from_layer" ]; then
      fail "$f:$line: #include \"$target\" joins peers: $to and $from are both layer $from_layer"
    fi
  done < <(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$f" |
           sed -E 's/^([0-9]+):[[:space:]]*#[[:space:]]*include[[:space:]]*"([^"]*)".*/\1:\2/')
done

if [ "$errors" -gt 0 ]; then
  echo "include_order.sh: $errors include(s) or folder(s) against the layers of $design"
  exit 1
fi
echo "include_order.sh: ${#files[@]} files, $includes includes, all downward (${#layer[@]} folders placed)"
