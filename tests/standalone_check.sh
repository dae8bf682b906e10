#!/usr/bin/env bash
# The repository stands alone: no tracked file may name the sibling
# directory of shared material or an absolute path of a machine (a home
# directory, a work directory, a temporary directory, or the directory the
# repository sits in right now); recorded runs in notes/results/ included. Run by ctest (StandaloneCheck):
#
#   bash tests/standalone_check.sh SOURCE_DIR
#
# Only files git tracks are read (git grep searches the tracked files of the
# working tree, so an edit not yet committed counts too), binary files
# skipped. When SOURCE_DIR is not the top of a git checkout (a tarball, an
# export), there is no list of tracked files: the check says so and passes.
#
# The patterns are assembled from pieces so that this file does not name
# them itself.
set -u

src=${1:?usage: standalone_check.sh SOURCE_DIR}
cd "$src" 2>/dev/null || { echo "standalone_check: cannot enter $src" >&2; exit 1; }
here=$(pwd -P)

if ! command -v git >/dev/null 2>&1; then
  echo "standalone_check: skipped: git is not installed, so the tracked files of $here are unknown"
  exit 0
fi
top=$(git rev-parse --show-toplevel 2>/dev/null) || top=""
if [ -z "$top" ] || [ "$(cd "$top" && pwd -P)" != "$here" ]; then
  echo "standalone_check: skipped: $here is not the top of a git checkout, so there is no list of tracked files"
  exit 0
fi

dot=.
slash=/
patterns=(
  "$dot$dot${slash}shared"     # the sibling directory of shared material
  "${slash}work$slash"
  "${slash}root$slash"
  "${slash}home$slash"
  "${slash}Users$slash"
  "${slash}tmp$slash"
)
parent=$(dirname "$here")
# The directory the checkout sits in, e.g. where a clone was made; "/"
# itself would match every absolute path and says nothing about this machine.
[ "$parent" != "/" ] && patterns+=("$parent")

args=()
for p in "${patterns[@]}"; do args+=(-e "$p"); done

found=$(git grep -n -I -F "${args[@]}" -- . 2>&1)
status=$?
if [ $status -eq 1 ]; then
  echo "standalone_check: ${#patterns[@]} patterns, no tracked file names a path outside the repository"
  exit 0
fi
if [ $status -ne 0 ]; then
  echo "standalone_check: git grep failed in $here: $found" >&2
  exit 1
fi
echo "standalone_check: tracked files name a path outside the repository (cite notes/ or the paper's equation and section numbers instead):" >&2
echo "$found" >&2
exit 1
