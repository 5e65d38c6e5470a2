#!/usr/bin/env bash
# The exported FMUs against the standard, outside the importer tests:
#   schema   modelDescription.xml of every architecture, FMI 3.0 and 2.0,
#            validated with xmllint against the FMI 3.0.2 / 2.0.5 schemas;
#            the archive read by Python's zipfile (CRC-32 of every entry)
#   symbols  nm -D: the binaries export the FMI functions and nothing else,
#            every function of the interface is there; readelf: they need
#            only libc, libm, the loader and libcjson.so.1 (carried, $ORIGIN)
# Usage: check_fmu.sh schema|symbols POWERTRAIN_TOOL SOURCE_ROOT SANITIZE
set -euo pipefail
what=$1 tool=$2 src=$3 sanitize=${4:-none}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
vehicles=("$src"/tests/data/powertrains/*.json paper000_ev paper000_ice paper000_hev paper001_tmed_phev)

if [ "$what" = schema ]; then
  if ! command -v xmllint >/dev/null; then
    echo "SKIP: xmllint is not installed (Debian package libxml2-utils): the schema validation did not run"
    exit 77
  fi
  n=0
  for v in 3 2; do
    mds=()
    for veh in "${vehicles[@]}"; do
      name=$(basename "$veh" .json)
      "$tool" fmu "$veh" -o "$tmp/$name-$v.fmu" --fmi "$v" >/dev/null
      mds+=("$tmp/$name-$v/modelDescription.xml")
      n=$((n + 1))
    done
    python3 -c 'import sys, zipfile
for f in sys.argv[1:]:
    z = zipfile.ZipFile(f)
    bad = z.testzip()
    if bad: sys.exit(f + ": CRC mismatch in " + bad)
    z.extractall(f[:-4])' "$tmp"/*-$v.fmu
    xmllint --noout --schema "$src/tests/data/fmi/fmi$v/fmi${v}ModelDescription.xsd" "${mds[@]}"
  done
  echo "schema: $n model descriptions valid (FMI 3.0.2 and 2.0.5 schemas), archives read by Python's zipfile"
  exit 0
fi

# symbols
fmi3=(GetVersion SetDebugLogging InstantiateModelExchange InstantiateCoSimulation InstantiateScheduledExecution
  FreeInstance EnterInitializationMode ExitInitializationMode EnterEventMode Terminate Reset
  GetFloat32 GetFloat64 GetInt8 GetUInt8 GetInt16 GetUInt16 GetInt32 GetUInt32 GetInt64 GetUInt64 GetBoolean
  GetString GetBinary GetClock SetFloat32 SetFloat64 SetInt8 SetUInt8 SetInt16 SetUInt16 SetInt32 SetUInt32
  SetInt64 SetUInt64 SetBoolean SetString SetBinary SetClock GetNumberOfVariableDependencies
  GetVariableDependencies GetFMUState SetFMUState FreeFMUState SerializedFMUStateSize SerializeFMUState
  DeserializeFMUState GetDirectionalDerivative GetAdjointDerivative EnterConfigurationMode ExitConfigurationMode
  GetIntervalDecimal GetIntervalFraction GetShiftDecimal GetShiftFraction SetIntervalDecimal SetIntervalFraction
  SetShiftDecimal SetShiftFraction EvaluateDiscreteStates UpdateDiscreteStates EnterContinuousTimeMode
  CompletedIntegratorStep SetTime SetContinuousStates GetContinuousStateDerivatives GetEventIndicators
  GetContinuousStates GetNominalsOfContinuousStates GetNumberOfEventIndicators GetNumberOfContinuousStates
  EnterStepMode GetOutputDerivatives DoStep ActivateModelPartition)
fmi2=(GetTypesPlatform GetVersion SetDebugLogging Instantiate FreeInstance SetupExperiment EnterInitializationMode
  ExitInitializationMode Terminate Reset GetReal GetInteger GetBoolean GetString SetReal SetInteger SetBoolean
  SetString GetFMUstate SetFMUstate FreeFMUstate SerializedFMUstateSize SerializeFMUstate DeSerializeFMUstate
  GetDirectionalDerivative SetRealInputDerivatives GetRealOutputDerivatives DoStep CancelStep GetStatus
  GetRealStatus GetIntegerStatus GetBooleanStatus GetStringStatus)
fail=0
for v in 3 2; do
  "$tool" fmu "$src/tests/data/powertrains/p2_simple.json" -o "$tmp/s$v.fmu" --fmi "$v" >/dev/null
  python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' "$tmp/s$v.fmu" "$tmp/s$v"
  plat=$([ "$v" = 3 ] && echo x86_64-linux || echo linux64)
  so="$tmp/s$v/binaries/$plat/powertrain.so"
  nm -D --defined-only "$so" | awk '{print $3}' | sort > "$tmp/exported$v"
  if [ "$v" = 3 ]; then names=("${fmi3[@]}"); else names=("${fmi2[@]}"); fi
  printf "fmi$v%s\n" "${names[@]}" | sort > "$tmp/standard$v"
  if ! diff "$tmp/standard$v" "$tmp/exported$v" > "$tmp/diff$v"; then
    echo "FMI $v binary: exported symbols differ from the standard's functions (< missing, > extra):"
    cat "$tmp/diff$v"
    fail=1
  fi
  needed=$(readelf -d "$so" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p' | sort | tr '\n' ' ')
  runpath=$(readelf -d "$so" | sed -n 's/.*(RUNPATH).*\[\(.*\)\]/\1/p')
  [ -f "$tmp/s$v/binaries/$plat/libcjson.so.1" ] || { echo "FMI $v: libcjson.so.1 is not carried"; fail=1; }
  [ "$runpath" = '$ORIGIN' ] || { echo "FMI $v: run path '$runpath', expected \$ORIGIN"; fail=1; }
  if [ "$sanitize" = none ]; then
    for lib in $needed; do
      case $lib in libc.so.6|libm.so.6|libcjson.so.1|ld-linux-x86-64.so.2) ;;
        *) echo "FMI $v binary needs $lib (only libc, libm, the loader and libcjson.so.1 allowed)"; fail=1 ;;
      esac
    done
  fi
  echo "FMI $v: $(wc -l < "$tmp/exported$v") symbols exported, all of them the standard's functions; needs: $needed; run path $runpath"
done
exit $fail
