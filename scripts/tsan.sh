#!/usr/bin/env bash
# Build in build-tsan with ThreadSanitizer and run the thread-safety test
# (several threads on shared read-only components, DP worker threads) and
# the unit tests that start threads.
set -euo pipefail
cd "$(dirname "$0")/.."
export TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1
bash scripts/build.sh build-tsan -Db_sanitize=thread -Db_lundef=false -Dpython_tests=false -Dbuildtype=debugoptimized
meson test -C build-tsan --print-errorlogs threads status dp dp_callbacks callbacks batch "$@"
