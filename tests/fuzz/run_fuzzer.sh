#!/usr/bin/env bash
# Run one libFuzzer harness for a bounded time over its seed corpus.
# Usage: run_fuzzer.sh FUZZER SECONDS [-LIBFUZZER_OPTION...] SEED_DIR...
# (PT_FUZZ_SECONDS overrides SECONDS; new inputs go to a temporary corpus)
# libFuzzer reports a finding with exit code 77 by default, which meson takes
# for "skipped": findings exit 1 here. Crashes are written to tests/fuzz/artifacts/; turn each into a regression
# file under tests/bad_inputs/ (with its manifest line) once fixed.
set -euo pipefail
fuzzer=$1; seconds=${PT_FUZZ_SECONDS:-$2}; shift 2
opts=()
while [ $# -gt 0 ] && [ "${1#-}" != "$1" ]; do opts+=("$1"); shift; done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
art=${PT_FUZZ_ARTIFACTS:-$(dirname "$0")/artifacts}
mkdir -p "$art"
"$fuzzer" -max_total_time="$seconds" -max_len=65536 -timeout=10 -rss_limit_mb=2048 \
  -error_exitcode=1 -timeout_exitcode=1 \
  -artifact_prefix="$art/" -print_final_stats=1 ${opts[@]+"${opts[@]}"} "$work" "$@" 2>&1 | tail -n 25
