#!/usr/bin/env bash
# valgrind memcheck (no errors, no leaks) of the C unit tests and of the
# command-line tool on every valid and malformed document in the repository.
set -euo pipefail
shopt -s nullglob
cd "$(dirname "$0")/.."
bash scripts/deps.sh valgrind
bash scripts/build.sh build
meson test -C build --setup valgrind --suite unit --print-errorlogs
vg=(valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible --quiet)
files=(tests/bad_inputs/*.json lib/components/data/*.json tests/fuzz/seeds/*.json)
files+=(examples/vehicles/*.json)
set +e
"${vg[@]}" ./build/examples/powertrain check "${files[@]}" >/dev/null 2>/tmp/pt-memcheck.$$
rc=$?
set -e
if [ $rc -eq 99 ]; then
  cat /tmp/pt-memcheck.$$ >&2
  echo "memcheck: errors in the command-line tool" >&2
  exit 1
fi
rm -f /tmp/pt-memcheck.$$
"${vg[@]}" ./build/examples/powertrain list --json >/dev/null
echo "memcheck: ${#files[@]} documents through 'powertrain check' and 'powertrain list' with no errors or leaks"
