#!/usr/bin/env bash
# The ctest ConformanceHashes: the hashes run_conformance.sh wrote into
# OUT_DIR/hashes.txt against tests/data/conformance/conformance.expected,
# line by line. A difference is printed as a diff (expected first). If the
# change is meant, `make conformance` rewrites the file, and the commit that
# changes it says why (notes/formats.md, "Conformance set").
#   bash tests/conformance/check_conformance.sh OUT_DIR
set -euo pipefail
out=${1:?usage: check_conformance.sh OUT_DIR}
cd "$(dirname "$0")/../.."
if ! diff tests/data/conformance/conformance.expected "$out/hashes.txt"; then
  echo "ConformanceHashes: the outputs above differ from tests/data/conformance/conformance.expected" \
       "(< expected, > this build). If the change is meant: make conformance, and say why in the commit." >&2
  exit 1
fi
echo "ConformanceHashes: $(wc -l < "$out/hashes.txt") outputs match tests/data/conformance/conformance.expected"
