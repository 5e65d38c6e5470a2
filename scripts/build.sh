#!/usr/bin/env bash
# Configure (once) and build libpowertrain into a build directory. Quiet on
# success; on failure prints the build output.
# Usage: scripts/build.sh [BUILD_DIR [MESON_OPTIONS...]]   (CC=clang works too)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
shift || true
bash scripts/deps.sh
log=$(mktemp)
trap 'rm -f "$log"' EXIT
if [ ! -f "$dir/build.ninja" ]; then
  if ! meson setup "$dir" "$@" >"$log" 2>&1; then cat "$log" >&2; exit 1; fi
fi
if ! ninja -C "$dir" >"$log" 2>&1; then cat "$log" >&2; exit 1; fi
