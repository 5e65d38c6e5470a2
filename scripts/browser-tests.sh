#!/usr/bin/env bash
# The workbench's browser tests (issue 18) for CI: installs Debian's chromium
# (scripts/deps.sh) and the npm packages of bindings/python/powertrain/web
# (npm ci: uplot, playwright-core, pinned by its package-lock.json), then
# runs the meson suite "browser" in BUILD_DIR (configured and built first if
# needed); a missing chromium or package fails here instead of skipping. Screenshots: BUILD_DIR/tests/browser/screenshots/.
# Usage: scripts/browser-tests.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build}
bash scripts/deps.sh chromium
# Node.js and npm: the machine's (Node 20 on the project's machines); Debian's
# packages when there are none (playwright-core 1.66 needs Node >= 20: with
# Debian 12's Node 18 npm ci says so)
command -v npm >/dev/null 2>&1 || bash scripts/deps.sh nodejs npm
if ! command -v npm >/dev/null 2>&1; then
  echo "browser-tests: npm is missing (Node 20 and npm are needed for playwright-core)" >&2
  exit 1
fi
(cd bindings/python/powertrain/web && npm ci --no-audit --no-fund --loglevel=error)
bash scripts/build.sh "$dir"
PT_BROWSER_REQUIRED=1 meson test -C "$dir" --print-errorlogs --suite browser
