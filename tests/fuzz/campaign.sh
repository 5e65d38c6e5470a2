#!/usr/bin/env bash
# The longer fuzzing campaign (issue 20): harnesses one after the other, at
# the lowest priority, each for its number of seconds, from its seeds (the
# options and seeds of tests/fuzz/meson.build) into a corpus kept under
# OUT/corpus-NAME; the whole log in OUT/NAME.log and one summary line per
# harness (executions, seconds, rate, coverage, findings) on stdout.
# Usage: campaign.sh BUILD_DIR OUT NAME=SECONDS...   e.g. build-fuzz /tmp/c struct=600 model=480
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$1; out=$2; shift 2
mkdir -p "$out"
for spec in "$@"; do
  name=${spec%%=*}; seconds=${spec#*=}
  opts=(); seeds=()
  case $name in
    check_json) seeds=("$root/tests/bad_inputs" "$root/lib/components/data" "$root/tests/fuzz/seeds") ;;
    cycle_csv) seeds=("$root/lib/components/data/cycles" "$root/tests/bad_inputs") ;;
    sim_restore) seeds=("$root/tests/fuzz/seeds_restore") ;;
    sim_calls) seeds=("$root/tests/fuzz/seeds_calls") ;;
    model) opts=(-entropic=0); seeds=("$root/tests/fuzz/seeds_model") ;;
    struct) seeds=("$root/tests/fuzz/seeds_struct" "$root/examples/vehicles") ;;
    *) echo "unknown harness $name" >&2; exit 2 ;;
  esac
  mkdir -p "$out/corpus-$name" "$out/artifacts-$name"
  start=$(date +%s)
  set +e
  nice -n 19 "$build/tests/fuzz/fuzz_$name" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
    -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$out/artifacts-$name/" "${opts[@]}" \
    "$out/corpus-$name" "${seeds[@]}" >"$out/$name.log" 2>&1
  rc=$?
  set -e
  end=$(date +%s)
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$out/$name.log")
  cov=$(grep -o 'cov: [0-9]* ft: [0-9]*' "$out/$name.log" | tail -n 1)
  found=$(find "$out/artifacts-$name" -type f | wc -l)
  echo "fuzz_$name: ${execs:-?} executions in $((end - start)) s ($(( ${execs:-0} / (end - start + 1) ))/s), $cov, corpus $(find "$out/corpus-$name" -type f | wc -l) inputs, exit $rc, artifacts $found"
done
