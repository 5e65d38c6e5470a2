#!/usr/bin/env bash
# Executions per CPU second of one harness: RUNS mutations (-seed=1, so the
# same inputs each time for the same code), or for RUNS = Ns N seconds, from
# its seed corpus into a fresh corpus, timed by the CPU time of the process
# (user + sys), which a loaded machine does not change as much as wall time.
# Usage: rate.sh FUZZER RUNS|SECONDSs SEED_DIR... [-- libFuzzer options]
set -euo pipefail
fuzzer=$1; runs=$2; shift 2
dirs=(); opts=()
while [ $# -gt 0 ]; do
  if [ "$1" = -- ]; then shift; opts=("$@"); break; fi
  dirs+=("$1"); shift
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$(dirname "$0")/artifacts"
case $runs in *s) limit=-max_total_time=${runs%s} ;; *) limit=-runs=$runs ;; esac
/usr/bin/time -f "%U %S" -o "$work/time" "$fuzzer" "$limit" -seed=1 -max_len=65536 \
  -print_final_stats=1 -artifact_prefix="$(dirname "$0")/artifacts/" ${opts[@]+"${opts[@]}"} "$work" "${dirs[@]}" >"$work/log" 2>&1 || { tail -n 30 "$work/log"; exit 1; }
execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/log")
cov=$(grep -o 'cov: [0-9]*' "$work/log" | tail -n 1)
read -r user sys <"$work/time"
awk -v n="$execs" -v u="$user" -v s="$sys" -v c="$cov" -v f="$(basename "$fuzzer")" \
  'BEGIN { printf "%s: %d executions in %.1f CPU s: %.0f per CPU s (%s)\n", f, n, u + s, n / (u + s), c }'
