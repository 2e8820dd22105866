#!/bin/sh
# SPDX-License-Identifier: MIT
# Builds the libFuzzer targets with clang (every library with -fsanitize=fuzzer-no-link,
# address,undefined) into build-fuzz/ and fuzzes each for SECONDS (default 60), one after
# another. Exits 1 on any crash, sanitizer report, timeout (> 10 s on one input), leak or
# out-of-memory (> 2048 MB); the input that did it is left in build-fuzz/artifacts/ — add it
# to tests/fuzz/regressions/KIND/ with the fix. New inputs collect in build-fuzz/corpus/;
# the seeds in tests/fuzz/corpus/ are only read.
#
# FUZZ_SEED (default 1) fixes libFuzzer's random seed, so a run is reproducible: CI, on the
# same or a slower machine, replays a prefix of the mutation sequence that a longer run with
# the same seed here has already gone through. FUZZ_SEED=0 lets libFuzzer pick a seed, for
# exploring.
set -eu
seconds=${1:-60}
seed=${FUZZ_SEED:-1}
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$root/build-fuzz
for tool in clang clang++; do
  if ! command -v $tool >/dev/null 2>&1; then
    echo "fuzz: $tool not found (scripts/setup.sh installs clang and libclang-rt-14-dev)" >&2
    exit 1
  fi
done
mkdir -p "$build"
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_FLAGS="$flags" -DLC_FUZZ=ON >"$build/configure.log" 2>&1 ||
  { cat "$build/configure.log" >&2; exit 1; }
cmake --build "$build" --target fuzz_scene fuzz_set fuzz_mesh fuzz_blend -j "${JOBS:-2}" >"$build/build.log" 2>&1 ||
  { cat "$build/build.log" >&2; exit 1; }

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS=suppressions=$root/tests/fuzz/lsan.supp:print_suppressions=0
mkdir -p "$build/artifacts"
failed=""
# target kind max_len dictionary
for spec in "scene 16384 scene.dict" "set 4096 scene.dict" "mesh 16384 mesh.dict" \
            "blend 1048576 blend.dict"; do
  set -- $spec
  kind=$1
  mkdir -p "$build/corpus/$kind"
  log=$build/fuzz_$kind.log
  echo "fuzz: $kind for ${seconds} s (log: $log)"
  # From build-fuzz/, so that relative mesh paths in fuzzed scenes stay inside it.
  if (cd "$build" && ./fuzz_$kind -seed="$seed" -max_total_time="$seconds" -max_len="$2" -timeout=10 \
        -rss_limit_mb=2048 -dict="$root/tests/fuzz/$3" -print_final_stats=1 \
        -artifact_prefix="$build/artifacts/$kind-" "$build/corpus/$kind" \
        "$root/tests/fuzz/corpus/$kind" $( [ -d "$root/tests/fuzz/regressions/$kind" ] &&
        echo "$root/tests/fuzz/regressions/$kind")) >"$log" 2>&1; then
    grep -E '^(Done|stat::number_of_executed_units|stat::peak_rss_mb)' "$log" | sed "s/^/fuzz: $kind: /"
  else
    echo "fuzz: $kind FAILED; last lines of $log:" >&2
    tail -n 40 "$log" >&2
    failed="$failed $kind"
  fi
done
nfailed=$(echo $failed | wc -w)
if [ -n "$failed" ]; then
  echo "fuzz: failed:$failed (inputs in $build/artifacts/)" >&2
  echo "fuzz: $((4 - nfailed)) passed, $nfailed failed"
  exit 1
fi
echo "fuzz: no crash, timeout or leak in $seconds s per target"
echo "fuzz: 4 passed, 0 failed"
