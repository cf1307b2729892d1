#!/usr/bin/env bash
# Runs one libFuzzer target for a fixed time. Usage: run_fuzzer.sh FUZZER SECONDS WORKDIR [ARGS...]
# Seeds come from tests/fuzz/corpus/<name>/ (read only); new inputs go to WORKDIR/corpus and any
# crash, leak, timeout (an input taking over 10 s), out-of-memory (2 GB) or sanitizer report
# leaves WORKDIR/<kind>-<hash> and makes the script exit nonzero with the command to reproduce it.
# ARGS pass through to libFuzzer.
set -uo pipefail
fuzzer=$1 seconds=$2 work=$3; shift 3
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
name="$(basename "$fuzzer")"
seeds="$here/corpus/${name#fuzz_}"
dict=(); [ -f "$here/${name#fuzz_}.dict" ] && dict=(-dict="$here/${name#fuzz_}.dict")
mkdir -p "$work/corpus"
touch "$work/.start"  # artifacts newer than this are this run's
# Its own sanitizer options, whatever the caller exported (fuzzers do not start MPI: no leak
# suppressions, and the fast unwinder keeps the executions per second high).
export ASAN_OPTIONS="abort_on_error=1:detect_leaks=1:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
unset LSAN_OPTIONS
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
  -artifact_prefix="$work/" "${dict[@]}" "$@" "$work/corpus" "$seeds" >"$work/log.txt" 2>&1
status=$?
tail -n 25 "$work/log.txt"
if [ $status -ne 0 ]; then
  echo "FINDING in $name (exit status $status); full log: $work/log.txt"
  find "$work" -maxdepth 1 -newer "$work/.start" \( -name 'crash-*' -o -name 'leak-*' -o \
    -name 'timeout-*' -o -name 'oom-*' \) -printf "reproduce: $fuzzer %p\n"
fi
exit $status
