#!/usr/bin/env bash
# Install into a temporary prefix, then build and run a C program against the
# installed library with pkg-config, run the installed tool, and import the
# installed Python package without PT_LIBRARY (what a user gets).
set -euo pipefail
cd "$(dirname "$0")/.."
prefix=$(mktemp -d)
trap 'rm -rf "$prefix" build-install' EXIT
bash scripts/build.sh build-install --prefix="$prefix" -Dpython_tests=false
meson install -C build-install >/dev/null
pc=$(dirname "$(find "$prefix" -name libpowertrain.pc | head -n 1)")
export PKG_CONFIG_PATH="$pc"
libdir=$(pkg-config --variable=libdir libpowertrain)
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
cc "$prefix/app.c" -o "$prefix/app" $(pkg-config --cflags --libs libpowertrain)
LD_LIBRARY_PATH="$libdir" "$prefix/app"
LD_LIBRARY_PATH="$libdir" "$prefix/bin/powertrain" --version
# the FMU binaries installed beside the library, where the installed tool's exporter looks first
test -f "$libdir/powertrain/fmu/pt_fmi3.so" && test -f "$libdir/powertrain/fmu/pt_fmi2.so"
LD_LIBRARY_PATH="$libdir" env -u PT_FMU_DIR "$prefix/bin/powertrain" fmu paper000_hev -o "$prefix/car.fmu"
site=$(dirname "$(find "$prefix" -name _install.py -path '*powertrain*' | head -n 1)")
env -u PT_LIBRARY PYTHONPATH="$(dirname "$site")" /usr/bin/python3 -c \
  "import powertrain; print('python package', powertrain.__version__, 'from', powertrain.library_path)"
echo "install: ok (library, headers, pkg-config, tool, FMU export and Python package under a temporary prefix)"
