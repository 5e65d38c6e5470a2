#!/usr/bin/env bash
# Build the libFuzzer harnesses with clang (ASan+UBSan) in build-fuzz and run
# the fuzz suite: each harness for PT_FUZZ_SECONDS (default 20) seconds.
# Usage: scripts/fuzz.sh [meson test arguments...]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/deps.sh clang libclang-rt-14-dev
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
CC=clang bash scripts/build.sh build-fuzz -Dfuzzers=true -Db_sanitize=address,undefined -Db_lundef=false \
  -Dpython_tests=false
meson test -C build-fuzz --suite fuzz --print-errorlogs "$@"
