#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang-16, ASan + UBSan, no GL) into build-fuzz/ and
# runs each for FUZZ_SECONDS (default 60) from its committed seed corpus (tests/fuzz/corpus/NAME).
# Fails on any crash, leak, sanitizer report, timeout (FUZZ_TIMEOUT s per input, default 10) or
# memory blow-up (FUZZ_RSS_MB, default 2048). Usage: scripts/fuzz.sh [TARGET...] (default: all).
# Findings land in build-fuzz/findings/; new inputs the fuzzer finds stay out of the committed corpus.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${FUZZ_BUILD_DIR:-build-fuzz}
SECONDS_EACH=${FUZZ_SECONDS:-60}
TIMEOUT=${FUZZ_TIMEOUT:-10}
RSS_MB=${FUZZ_RSS_MB:-2048}

cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEYESIM_FUZZ=ON \
  -DCMAKE_C_COMPILER=clang-16 -DCMAKE_CXX_COMPILER=clang++-16 >/dev/null
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for src in tests/fuzz/fuzz_*.cpp; do targets+=("$(basename "$src" .cpp | sed 's/^fuzz_//')"); done
fi
cmake --build "$BUILD_DIR" -j"$(nproc)" --target "${targets[@]/#/fuzz_}"

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:allocator_may_return_null=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Leaks inside third-party libraries that CI already knows (OpenImageIO, Mesa): .ci/lsan.supp.
export LSAN_OPTIONS=suppressions=$PWD/.ci/lsan.supp:print_suppressions=0
mkdir -p "$BUILD_DIR/findings"
status=0
for t in "${targets[@]}"; do
  work="$BUILD_DIR/corpus/$t"   # the committed seeds plus what this run finds
  mkdir -p "$work"
  echo "== fuzz $t: ${SECONDS_EACH} s"
  # Sanitizer reports go to a file (log_path), where the decoders' silenced stderr cannot lose them.
  if ! ASAN_OPTIONS="$ASAN_OPTIONS:log_path=$BUILD_DIR/findings/$t-sanitizer" \
      UBSAN_OPTIONS="$UBSAN_OPTIONS:log_path=$BUILD_DIR/findings/$t-sanitizer" \
      "$BUILD_DIR/tests/fuzz/fuzz_$t" -max_total_time="$SECONDS_EACH" -timeout="$TIMEOUT" -rss_limit_mb="$RSS_MB" \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$BUILD_DIR/findings/$t-" \
      "$work" "tests/fuzz/corpus/$t" > "$BUILD_DIR/findings/$t.log" 2>&1; then
    echo "fuzz $t: FAILED (log: $BUILD_DIR/findings/$t.log)"
    tail -40 "$BUILD_DIR/findings/$t.log"
    # The decoders' stderr is silenced while they run (io/quiet_stderr.h), so libFuzzer's own
    # report can be missing from the log: the artifact's name (crash-, oom-, timeout-, leak-)
    # says what was found, the sanitizer's report is in NAME-sanitizer.PID. Replay:
    # $BUILD_DIR/tests/fuzz/fuzz_$t FILE.
    for f in "$BUILD_DIR/findings/$t"-*; do
      [ -e "$f" ] || continue
      echo "finding: $f ($(stat -c %s "$f") bytes)"
      case "$f" in *-sanitizer.*) head -40 "$f" ;; esac
    done
    status=1
  else
    grep -E "^stat::number_of_executed_units|^#[0-9]+.*DONE" "$BUILD_DIR/findings/$t.log" | tail -2 || true
  fi
done
[ $status -eq 0 ] && echo "fuzz: all ${#targets[@]} targets ran ${SECONDS_EACH} s each without a finding"
exit $status
