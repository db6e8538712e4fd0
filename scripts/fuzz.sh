#!/bin/bash
# Builds the libFuzzer harnesses of Testing/Fuzz with clang 14 (AddressSanitizer and
# UndefinedBehaviorSanitizer on) in build-fuzz/ and runs each for SECONDS (default 60): the OFF
# parser, the format-dispatching parser, and the pipeline on small meshes. Each starts from its
# seed corpus (Testing/Fuzz/Corpus/<harness>, copied: the repository's corpus is not changed) and
# its regression files. A crash, a hang (over 10 s on one input) or more than 2 GB on one input
# stops that harness and leaves the input in build-fuzz/artifacts/<harness>/: add it to
# Testing/Fuzz/Regressions/<harness>/ with the fix, and ctest replays it from then on.
#
# usage: scripts/fuzz.sh [SECONDS]
source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
SECONDS_PER_HARNESS=${1:-60}
BUILD="$MESHSKELETON_ROOT/build-fuzz"
FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
LAUNCHER=()
if command -v ccache > /dev/null; then
  LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi
mkdir -p "$BUILD"
cmake -S "$MESHSKELETON_ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release \
  -DPython3_EXECUTABLE=/usr/bin/python3 -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
  "${LAUNCHER[@]}" "-DCMAKE_C_FLAGS=$FLAGS" "-DCMAKE_CXX_FLAGS=$FLAGS" \
  -DMESHSKELETON_BUILD_FUZZERS=ON > "$BUILD/configure.log"
HARNESSES=(OFFParser MeshFileParser Pipeline)
cmake --build "$BUILD" --parallel "$(nproc)" --target "${HARNESSES[@]/#/Fuzz}"

export ASAN_OPTIONS="detect_leaks=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
failed=0
for harness in "${HARNESSES[@]}"; do
  corpus="$BUILD/corpus/$harness"
  artifacts="$BUILD/artifacts/$harness/"
  mkdir -p "$corpus" "$artifacts"
  cp -n "$MESHSKELETON_ROOT/Testing/Fuzz/Corpus/$harness/"* "$corpus/"
  max_len=4096
  [ "$harness" = Pipeline ] && max_len=512
  echo "== Fuzz$harness for $SECONDS_PER_HARNESS s"
  if ! "$BUILD/bin/Fuzz$harness" -max_total_time="$SECONDS_PER_HARNESS" -timeout=10 \
    -rss_limit_mb=2048 -max_len="$max_len" -print_final_stats=1 -artifact_prefix="$artifacts" \
    "$corpus" "$MESHSKELETON_ROOT/Testing/Fuzz/Regressions/$harness" 2> "$BUILD/Fuzz$harness.log"; then
    failed=1
    echo "Fuzz$harness found a failure: $(ls "$artifacts")"
  fi
  grep -E "^stat::(number_of_executed_units|average_exec_per_sec|peak_rss_mb)|^Done|ERROR" \
    "$BUILD/Fuzz$harness.log" || true
done
exit $failed
