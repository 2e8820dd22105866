#!/bin/sh
# SPDX-License-Identifier: MIT
# Regenerates tests/abi/lucerna.symbols, the list of functions liblucerna.so exports, from the
# built library (after adding or removing an lc_* function in include/lucerna/):
#     make && scripts/update-symbols.sh [build/liblucerna.so]
# The `abi_symbols` test fails until the committed list matches the library.
set -eu
cd "$(dirname "$0")/.."
lib=${1:-build/liblucerna.so}
nm -D --defined-only "$lib" | awk '{print $NF}' | LC_ALL=C sort > tests/abi/lucerna.symbols
echo "tests/abi/lucerna.symbols: $(wc -l < tests/abi/lucerna.symbols) symbols"
