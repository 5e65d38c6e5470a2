#!/usr/bin/env bash
# The workbench's browser test (tests/browser/workbench.test.js): Debian's
# chromium, headless, driven by playwright-core from
# bindings/python/powertrain/web/node_modules (`npm ci` there). Exits 77
# (meson: skipped) when chromium, node or node_modules are missing, unless
# PT_BROWSER_REQUIRED=1.
# Usage: run.sh OUT_DIR   with PT_CLI, PT_LIBRARY and PYTHONPATH set (meson does).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
out=${1:?usage: run.sh OUT_DIR}
chromium=${CHROMIUM:-/usr/bin/chromium}
nm=${PT_WEB_NODE_MODULES:-$root/bindings/python/powertrain/web/node_modules}
# PT_BROWSER_REQUIRED=1 (scripts/browser-tests.sh, CI): a missing piece fails instead
skip() { echo "SKIP: $*"; [ "${PT_BROWSER_REQUIRED:-}" = 1 ] && exit 1; exit 77; }
[ -x "$chromium" ] || skip "no chromium at $chromium (apt-get install chromium, or set CHROMIUM)"
command -v node >/dev/null 2>&1 || skip "no node on PATH"
[ -d "$nm/playwright-core" ] || skip "no $nm/playwright-core (npm ci in bindings/python/powertrain/web)"
[ -f "$nm/uplot/dist/uPlot.iife.min.js" ] || skip "no uplot in $nm (npm ci in bindings/python/powertrain/web)"
: "${PT_CLI:?PT_CLI: the powertrain command-line tool}"
rm -rf "$out"
mkdir -p "$out"
export OUT=$out CHROMIUM=$chromium PT_WEB_NODE_MODULES=$nm PT_SOURCE_ROOT=$root
exec node "$here/workbench.test.js"
