#!/usr/bin/env bash
# Build libpowertrain and run the built-in default study (the README demo).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh build
exec ./build/examples/powertrain "$@"
