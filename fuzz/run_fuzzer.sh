#!/usr/bin/env bash
# Runs one libFuzzer target the project's way.
#   run_fuzzer.sh BINARY SEEDS DICT WORKDIR runs N      the ctest run: fresh WORKDIR, -seed=1,
#                                                       N inputs — the same run every time
#   run_fuzzer.sh BINARY SEEDS DICT WORKDIR seconds S   the long run (./dev.sh fuzz): WORKDIR's
#                                                       corpus kept between runs, S seconds
# Limits (issue 15: no hang over 20 s, no RSS over 1 GB on files under 1 MB):
# -timeout=20 makes a slow input a failure, -rss_limit_mb=1024 (and with it
# malloc_limit_mb) a memory-hungry one; -max_len=65536 lets mutations grow deep
# nesting and long arrays. A crash, hang or sanitizer report leaves its input in
# WORKDIR/artifacts/ and fails the run.
set -uo pipefail
bin="$1" seeds="$2" dict="$3" work="$4" mode="$5" amount="$6"
name=$(basename "$bin")
case "$mode" in
  runs) rm -rf "$work"; limit=(-seed=1 -runs="$amount") ;;
  seconds) limit=(-max_total_time="$amount") ;;
  *) echo "run_fuzzer.sh: mode must be runs or seconds"; exit 2 ;;
esac
mkdir -p "$work/corpus" "$work/artifacts"
# halt_on_error: the first UBSan report ends the run as a crash would.
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
export ASAN_OPTIONS="detect_leaks=1:allocator_may_return_null=0${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
"$bin" "${limit[@]}" -timeout=20 -rss_limit_mb=1024 -max_len=65536 -dict="$dict" -print_final_stats=1 \
    -artifact_prefix="$work/artifacts/" "$work/corpus" "$seeds" 2>&1 | tail -n 60
rc=${PIPESTATUS[0]}
found=$(find "$work/artifacts" -type f | sort)
if [ "$rc" -ne 0 ] || [ -n "$found" ]; then
  echo "$name: FAILED (exit $rc). Inputs that crashed, hung or ran out of memory:"
  echo "${found:-  (none saved)}"
  echo "Save each as tests/data/fuzz/${name#fuzz_}/<what-it-is> so fuzz_replay_${name#fuzz_} replays it."
  exit 1
fi
echo "$name: $mode $amount, no crash, hang or sanitizer report"
