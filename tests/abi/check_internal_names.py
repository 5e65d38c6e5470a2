#!/usr/bin/env python3
"""Internal names are visibly internal (issue 14): every global symbol the
library's objects define, and every static inline function of lib/'s
headers, is either a public pt_ name (declared in include/) or starts with
pt__ (as libgit2's git__ and SQLite's sqlite3Foo mark theirs).

Usage: check_internal_names.py --include DIR --lib-src DIR --archive libpowertrain_internal.a
       check_internal_names.py --self-test ...   (the check must fail on a planted name)
"""
import argparse
import os
import re
import subprocess
import sys


def public_names(include_dir):
    names = set()
    for dp, _, files in os.walk(include_dir):
        for f in files:
            with open(os.path.join(dp, f), encoding="utf-8") as fh:
                names |= set(re.findall(r"\bpt_\w+", fh.read()))
    return names


def defined_names(archive, lib_src):
    out = subprocess.run(["nm", "-g", "--defined-only", archive], capture_output=True, text=True, check=True).stdout
    names = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) == 3 and parts[1] in "TDBRC":
            names[parts[2]] = os.path.basename(archive)
    for dp, _, files in os.walk(lib_src):
        for f in files:
            if f.endswith(".h"):
                path = os.path.join(dp, f)
                with open(path, encoding="utf-8") as fh:
                    for m in re.finditer(r"static inline [\w\s\*]*?\b(pt_\w+)\s*\(", fh.read()):
                        names[m.group(1)] = os.path.relpath(path, lib_src)
    return names


def offenders(names, public):
    return sorted((n, where) for n, where in names.items()
                  if n.startswith("pt") and not n.startswith("pt__") and n not in public)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--include", required=True)
    ap.add_argument("--lib-src", required=True)
    ap.add_argument("--archive", required=True)
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    public = public_names(a.include)
    names = defined_names(a.archive, a.lib_src)
    if a.self_test:
        names["pt_planted_internal"] = "self-test"
        bad = offenders(names, public)
        ok = ("pt_planted_internal", "self-test") in bad
        print("self-test: a planted internal name without pt__ is %s" % ("found" if ok else "NOT found"))
        return 0 if ok else 1
    bad = offenders(names, public)
    print("%d global or inline names checked, %d public, %d internal without pt__" %
          (len(names), sum(1 for n in names if n in public), len(bad)))
    for n, where in bad:
        print("  %s (%s): internal, expected the pt__ prefix" % (n, where))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
