#!/usr/bin/env python3
"""Enum constants are stable ABI: every constant in enum_values.txt keeps
its value (an alias kept for a renamed one counts: it must still compile to
the same value); a *_COUNT may only grow. The values are the compiler's, from a program that
includes powertrain.h, so X-macro lists are checked as expanded. Constants
not yet in the file are listed (add them when they are released).

Usage: check_enums.py --cc CC --values enum_values.txt -I DIR [-I DIR ...]
       check_enums.py ... --self-test   a changed value must be caught
"""
import argparse
import glob
import os
import re
import subprocess
import sys
import tempfile


def header_constants(inc_dirs):
    """PT_ constants of the enums and X-macro lists of the public headers."""
    names = set()
    for d in inc_dirs:
        for h in glob.glob(os.path.join(d, "powertrain", "*.h")):
            src = re.sub(r"/\*.*?\*/", " ", open(h, encoding="utf-8").read(), flags=re.S)
            for m in re.finditer(r"typedef\s+enum\s+\w*\s*\{(.*?)\}", src, re.S):
                names.update(re.findall(r"\b(PT_\w+)\s*=", m.group(1)))
            names.update(re.findall(r"\bX\((PT_\w+),\s*-?\d+", src))
    return {n for n in names if not n.endswith("_ENUM_")}


def compiled_values(cc, incs, names):
    with tempfile.TemporaryDirectory() as tmp:
        src, exe = os.path.join(tmp, "enums.c"), os.path.join(tmp, "enums")
        with open(src, "w") as f:
            f.write("#include <stdio.h>\n#include <powertrain.h>\nint main(void)\n{\n")
            for n in sorted(names):
                f.write('    printf("%s %%lld\\n", (long long)%s);\n' % (n, n))
            f.write("    return 0;\n}\n")
        r = subprocess.run([cc, "-std=c99"] + ["-I" + d for d in incs] + [src, "-o", exe], capture_output=True, text=True)
        if r.returncode != 0:
            return None, r.stderr
        out = subprocess.run([exe], capture_output=True, text=True, check=True).stdout
    return dict((line.split()[0], int(line.split()[1])) for line in out.splitlines()), ""


def compare(frozen, got):
    """A constant keeps its value; a count (*_COUNT) may grow as entries are appended, never shrink."""
    def ok(n, v):
        g = got.get(n)
        return g == v or (g is not None and n.endswith("_COUNT") and g > v)
    return ["%s: expected %d, got %s" % (n, v, got.get(n, "(missing)")) for n, v in sorted(frozen.items()) if not ok(n, v)]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cc", required=True)
    ap.add_argument("--values", required=True)
    ap.add_argument("-I", dest="inc", action="append", default=[])
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    frozen = dict((l.split()[0], int(l.split()[1])) for l in open(a.values) if l.strip())
    names = set(frozen) | header_constants(a.inc)
    got, err = compiled_values(a.cc, a.inc, names)
    if got is None:
        print("a frozen constant no longer compiles (removed without an alias?):\n" + err)
        return 1
    if a.self_test:
        plain = [n for n in sorted(frozen) if not n.endswith("_COUNT")]
        some, count = plain[len(plain) // 2], "PT_BW_FIG_COUNT"
        cases = [("a changed value of " + some, {some: got[some] + 1}), ("a removed " + some, {some: None}),
                 ("a shrunk " + count, {count: got[count] - 1})]
        for what, change in cases:
            bad = {k: v for k, v in dict(got, **change).items() if v is not None}
            if not compare(frozen, bad):
                print("self-test: %s was not caught" % what)
                return 1
        if compare(frozen, dict(got, **{count: got[count] + 1})):
            print("self-test: a grown %s was refused" % count)
            return 1
        print("self-test ok: %s caught; a grown count accepted" % "; ".join(w for w, _ in cases))
        return 0
    errors = compare(frozen, got)
    for e in errors:
        print("enum value changed: " + e)
    new = sorted(set(got) - set(frozen))
    if new:
        print("%d constants not yet frozen in %s: %s" % (len(new), os.path.basename(a.values), " ".join(new)))
    if errors:
        return 1
    print("enum values ok: %d frozen constants keep their values" % len(frozen))
    return 0


if __name__ == "__main__":
    sys.exit(main())
