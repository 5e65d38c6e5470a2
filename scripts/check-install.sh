#!/usr/bin/env bash
# Install into a temporary prefix and use it as a user would, in a clean
# environment (env -i PATH=/usr/bin:/bin: no LD_LIBRARY_PATH, no PYTHONPATH
# but the one entry the docs name, no PT_LIBRARY):
#   - a C program built with `pkg-config --cflags --libs libpowertrain`;
#   - the installed tool (found through its run path), a backward UDDS run
#     whose JSON must equal the build tree's;
#   - `import powertrain` under Debian's /usr/bin/python3 with
#     PYTHONPATH=PREFIX/lib/python3.X/dist-packages (getting-started.md), the
#     same backward run, whose fuel and final SOC must equal the tool's;
# then, by configuring only, that prefixes /usr/local and /usr put the package
# where /usr/bin/python3 looks with no PYTHONPATH at all.
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(mktemp -d /tmp/pt-install.XXXXXX)
trap 'rm -rf "$prefix" build-install build-install-usr build-install-usrlocal' EXIT
bash scripts/build.sh build-install --prefix="$prefix" -Dpython_tests=false
meson install -C build-install >/dev/null
clean=(env -i PATH=/usr/bin:/bin HOME="$prefix")
fail() { echo "check-install: $*" >&2; exit 1; }

# C: pkg-config finds the library (PKG_CONFIG_PATH is the one thing to add);
# the program records the libdir as its run path.
pc=$(dirname "$(find "$prefix" -name libpowertrain.pc | head -n 1)")
cat > "$prefix/app.c" <<'C'
#include <stdio.h>
#include <string.h>
#include <powertrain.h>

int main(void)
{
    const char *json = "{\"type\": \"table1d\", \"x\": [0, 10], \"y\": [1, 3]}";
    pt_table1d *t;
    if (pt_table1d_new_from_json(&t, json, strlen(json)) != PT_OK) {
        fprintf(stderr, "error: %s\n", pt_last_error());
        return 1;
    }
    double y;
    pt_table1d_eval(&y, t, 2.5);
    printf("libpowertrain %s: y(2.5) = %g\n", pt_version_string(), y);
    pt_table1d_free(t);
    return y == 1.5 ? 0 : 1;
}
C
"${clean[@]}" PKG_CONFIG_PATH="$pc" sh -c \
  'cc "$1/app.c" -o "$1/app" $(pkg-config --cflags --libs libpowertrain) -Wl,-rpath,"$(pkg-config --variable=libdir libpowertrain)"' \
  sh "$prefix"
"${clean[@]}" "$prefix/app"

# The tool: runs with nothing on the loader path, and computes what the build
# tree's tool computes.
"${clean[@]}" "$prefix/bin/powertrain" --version
"${clean[@]}" "$prefix/bin/powertrain" cycle paper000_hev --cycle UDDS --json > "$prefix/installed.json" \
  || fail "the installed tool failed (exit $?)"
build-install/examples/powertrain cycle paper000_hev --cycle UDDS --json > "$prefix/build.json"
cmp -s "$prefix/installed.json" "$prefix/build.json" \
  || fail "the installed tool's UDDS run differs from the build tree's"
# the FMU binaries installed beside the library, where the installed tool's exporter looks
libdir=$(PKG_CONFIG_PATH="$pc" pkg-config --variable=libdir libpowertrain)
test -f "$libdir/powertrain/fmu/pt_fmi3.so" && test -f "$libdir/powertrain/fmu/pt_fmi2.so" \
  || fail "the FMU binaries are not installed in $libdir/powertrain/fmu"
"${clean[@]}" "$prefix/bin/powertrain" fmu paper000_hev -o "$prefix/car.fmu" >/dev/null \
  || fail "the installed tool could not export an FMU (exit $?)"

# Python: Debian's interpreter, the one path the docs name.
pyver=$(/usr/bin/python3 -c 'import sys; print("%d.%d" % sys.version_info[:2])')
site="$prefix/lib/python$pyver/dist-packages"
"${clean[@]}" PYTHONPATH="$site" /usr/bin/python3 - "$prefix" "$prefix/installed.json" <<'PY'
import json, os, sys
import powertrain
prefix, tool = sys.argv[1], sys.argv[2]
assert powertrain.__file__.startswith(prefix + "/"), "imported %s, not the installed package" % powertrain.__file__
assert powertrain.library_path.startswith(prefix + "/"), "loaded %s, not the installed library" % powertrain.library_path
s = powertrain.BackwardSimulation.from_file("paper000_hev").run("UDDS")
t = json.load(open(tool))["result"]
for key in ("fuel_g", "soc_final", "distance_m"):
    assert s[key] == t[key], "%s: Python %r, tool %r" % (key, s[key], t[key])
assert s["fuel_g"] > 0, "a hybrid's UDDS run burns fuel"
print("python package %s from %s: UDDS fuel %.3f g, final SOC %.4f (= the tool's)"
      % (powertrain.__version__, powertrain.library_path, s["fuel_g"], s["soc_final"]))
PY

# Prefixes /usr/local and /usr: the package's directory is on the search path
# of /usr/bin/python3 as it starts in a clean environment.
syspath=$("${clean[@]}" /usr/bin/python3 -c 'import sys; print("\n".join(sys.path))')
for p in /usr/local:build-install-usrlocal /usr:build-install-usr; do
  meson setup "${p#*:}" --prefix="${p%%:*}" -Dpython_tests=false >/dev/null
  dir=$(meson introspect --installed "${p#*:}" | /usr/bin/python3 -c \
    'import json, os, sys; print(next(os.path.dirname(os.path.dirname(v)) for v in json.load(sys.stdin).values() if v.endswith("/powertrain/_install.py")))')
  grep -qxF "$dir" <<<"$syspath" || fail "prefix ${p%%:*}: the package goes to $dir, not on /usr/bin/python3's path"
  echo "prefix ${p%%:*}: the package goes to $dir, on /usr/bin/python3's path"
done
echo "install: ok (C program via pkg-config, the tool by its run path and the Python package, in a clean environment)"
