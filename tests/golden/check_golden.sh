#!/usr/bin/env bash
# The ctest GoldenRuns: reruns the golden runs (make_golden.sh) and compares
# their hashes with tests/golden/golden.expected, line by line.
#   bash tests/golden/check_golden.sh BUILD_DIR
# A difference is printed as a diff (expected first). If the change of
# those stage outputs is meant, `make golden` rewrites the file, and the
# commit that changes it says why (notes/formats.md, "Golden runs").
set -euo pipefail
build=${1:?usage: check_golden.sh BUILD_DIR}
cd "$(dirname "$0")/../.."
got=$(mktemp)
trap 'rm -f "$got"' EXIT
bash tests/golden/make_golden.sh "$build" > "$got"
if ! diff tests/golden/golden.expected "$got"; then
  echo "GoldenRuns: the stage outputs above differ from tests/golden/golden.expected" \
       "(< expected, > this build). If the change is meant: make golden, and say why in the commit." >&2
  exit 1
fi
echo "GoldenRuns: $(wc -l < "$got") stage outputs match tests/golden/golden.expected"
