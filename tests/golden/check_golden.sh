#!/usr/bin/env bash
# The ctests GoldenRuns and GoldenRunsPlain: rerun the golden runs
# (make_golden.sh) and compare their hashes with tests/golden/golden.expected,
# line by line; with --plain, every run on the plain tier (the same hashes).
#   bash tests/golden/check_golden.sh BUILD_DIR [--plain]
# A difference is printed as a diff (expected first). If the change of
# those stage outputs is meant, `make golden` rewrites the file, and the
# commit that changes it says why (notes/formats.md, "Golden runs").
set -euo pipefail
build=${1:?usage: check_golden.sh BUILD_DIR}
cd "$(dirname "$0")/../.."
got=$(mktemp)
trap 'rm -f "$got"' EXIT
tier=fast
case "${2:-}" in '') ;; --plain) tier=plain ;; *) echo "check_golden.sh: unknown argument $2" >&2; exit 2 ;; esac
name=GoldenRuns
[ "$tier" = plain ] && name=GoldenRunsPlain
GOLDEN_TIER=$tier bash tests/golden/make_golden.sh "$build" > "$got"
if ! diff tests/golden/golden.expected "$got"; then
  echo "$name: the stage outputs above differ from tests/golden/golden.expected" \
       "(< expected, > this build). If the change is meant: make golden, and say why in the commit." >&2
  exit 1
fi
echo "$name: $(wc -l < "$got") stage outputs match tests/golden/golden.expected"
