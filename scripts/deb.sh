#!/usr/bin/env bash
# Build the Debian packages (libpowertrain0, libpowertrain-dev,
# python3-powertrain, powertrain-tools) from a copy of the tree with
# `dpkg-buildpackage -us -uc -b`, check them with lintian (any error or
# warning fails), install them with apt-get, use them as a user would in a
# clean environment (the tool, /usr/bin/python3 and a C program built with
# pkg-config each run a backward UDDS run of paper000_hev and must agree to
# the bit), then remove them. Debian 12, as root (or with sudo).
# Usage: scripts/deb.sh [--keep DIR]   (--keep: copy the .debs to DIR)
# The package build runs the test suite (dh_auto_test) unless
# DEB_BUILD_OPTIONS has nocheck.
set -euo pipefail
keep=""
if [ "${1:-}" = "--keep" ]; then keep=$(realpath -m "${2:?--keep needs a directory}"); fi
cd "$(dirname "$0")/.."
bash scripts/deps.sh debhelper dh-python dpkg-dev fakeroot help2man lintian pkgconf libcjson-dev
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
packages=(libpowertrain0 libpowertrain-dev python3-powertrain powertrain-tools)
for p in "${packages[@]}"; do
  if dpkg -s "$p" >/dev/null 2>&1; then
    echo "deb: $p is installed already; remove it first (this script removes what it installs)" >&2
    exit 1
  fi
done
work=$(mktemp -d /tmp/pt-deb.XXXXXX)
installed=0
cleanup() {
  if [ "$installed" = 1 ]; then
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 purge -y -qq "${packages[@]}" >/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "deb: $*" >&2; exit 1; }

# Every version node of the linker script has its line in the symbols file.
for node in $(grep -oE '^PT_[0-9_.]+' lib/libpowertrain.map); do
  grep -qxF " (symver)$node ${node#PT_}.0" debian/libpowertrain0.symbols \
    || fail "debian/libpowertrain0.symbols has no line ' (symver)$node ...' for lib/libpowertrain.map's node $node"
done

# Out of tree: the files git knows (tracked and new, not ignored), or the
# whole tree without build directories when this is not a git checkout.
src="$work/libpowertrain"
mkdir "$src"
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  git ls-files -z --cached --others --exclude-standard | xargs -0 -I{} sh -c '[ -e "$1" ] && printf "%s\0" "$1"' sh {} \
    | tar -c --null -T - | tar -x -C "$src"
else
  tar -c --exclude='./build*' --exclude='./_build*' --exclude='./obj-*' . | tar -x -C "$src"
fi

echo "deb: dpkg-buildpackage -us -uc -b (DEB_BUILD_OPTIONS=${DEB_BUILD_OPTIONS:-})"
t0=$(date +%s)
log="$work/build.log"
if ! (cd "$src" && DEB_BUILD_OPTIONS="parallel=2 ${DEB_BUILD_OPTIONS:-}" dpkg-buildpackage -us -uc -b) >"$log" 2>&1; then
  tail -n 80 "$log" >&2
  fail "dpkg-buildpackage failed (log above)"
fi
grep -E '^ *Ok: |^ *Fail: |^ *Skipped: ' "$log" || echo "deb: tests not run in the package build (nocheck)"
echo "deb: built in $(( $(date +%s) - t0 )) s: $(cd "$work" && ls ./*.deb | tr '\n' ' ')"

echo "deb: lintian"
lintian --fail-on error,warning --display-info "$work"/*.changes || fail "lintian reports the tags above"

echo "deb: apt-get install"
installed=1
debs=()
for p in "${packages[@]}"; do debs+=("$(ls "$work/${p}_"*.deb)"); done
$SUDO env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=600 install -y -qq "${debs[@]}" >/dev/null
if [ -n "$keep" ]; then mkdir -p "$keep" && cp "$work"/*.deb "$keep"/; fi

clean=(env -i PATH=/usr/bin:/bin HOME="$work")
lib=$(dpkg -L libpowertrain0 | grep -E '/libpowertrain\.so\.0$')
objdump -p "$lib" | grep -qE 'SONAME +libpowertrain\.so\.0$' || fail "$lib has no soname libpowertrain.so.0"
if readelf -d /usr/bin/powertrain | grep -qE 'RPATH|RUNPATH'; then fail "/usr/bin/powertrain has a run path"; fi

# The tool, on a built-in vehicle.
"${clean[@]}" powertrain --version
"${clean[@]}" powertrain check paper000_hev >/dev/null
"${clean[@]}" powertrain cycle paper000_hev --cycle UDDS --json > "$work/tool.json"
"${clean[@]}" man -w powertrain >/dev/null || fail "no manual page for powertrain"

# The Python package, with Debian's interpreter and nothing added to its path.
"${clean[@]}" /usr/bin/python3 - "$work/tool.json" <<'PY'
import json, sys
import powertrain
assert powertrain.__file__.startswith("/usr/lib/python3/dist-packages/powertrain/"), powertrain.__file__
s = powertrain.BackwardSimulation.from_file("paper000_hev").run("UDDS")
t = json.load(open(sys.argv[1]))["result"]
for key in ("fuel_g", "soc_final", "distance_m"):
    assert s[key] == t[key], "%s: Python %r, tool %r" % (key, s[key], t[key])
assert s["fuel_g"] > 0, "a hybrid's UDDS run burns fuel"
print("python3-powertrain %s (library %s): UDDS fuel %.3f g, final SOC %.4f (= the tool's)"
      % (powertrain.__version__, powertrain.library_path, s["fuel_g"], s["soc_final"]))
PY

# A C program against libpowertrain-dev, by pkg-config.
cat > "$work/app.c" <<'C'
#include <stdio.h>
#include <powertrain.h>

int main(void)
{
    pt_powertrain *p = NULL;
    pt_cycle *c = NULL;
    pt_backward *b = NULL;
    double fuel_g, soc_final;
    if (pt_powertrain_new_builtin(&p, "paper000_hev") != PT_OK || pt_cycle_new_builtin(&c, "UDDS") != PT_OK
        || pt_backward_new(&b, p) != PT_OK || pt_backward_run(b, c, -1.0, 0) != PT_OK
        || pt_backward_figure(&fuel_g, b, PT_BWF_FUEL_G) != PT_OK
        || pt_backward_figure(&soc_final, b, PT_BWF_SOC_FINAL) != PT_OK) {
        fprintf(stderr, "error: %s\n", pt_last_error());
        return 1;
    }
    printf("{\"fuel_g\": %.17g, \"soc_final\": %.17g}\n", fuel_g, soc_final);
    pt_backward_free(b);
    pt_cycle_free(c);
    pt_powertrain_free(p);
    return 0;
}
C
"${clean[@]}" sh -c 'cc "$1/app.c" -o "$1/app" $(pkg-config --cflags --libs libpowertrain)' sh "$work"
"${clean[@]}" "$work/app" > "$work/c.json"
/usr/bin/python3 - "$work/c.json" "$work/tool.json" <<'PY'
import json, sys
c, t = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))["result"]
for key in c:
    assert c[key] == t[key], "%s: C %r, tool %r" % (key, c[key], t[key])
print("C program via pkg-config libpowertrain: UDDS fuel %.3f g (= the tool's)" % c["fuel_g"])
PY

echo "deb: ok (built, lintian clean, installed, the tool, Python and C agree; removing the packages)"
