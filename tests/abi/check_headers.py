#!/usr/bin/env python3
"""Each public header compiles on its own as C99 and as C++11 with
-Wall -Wextra -pedantic -Werror.

Usage: check_headers.py --cc CC --cxx CXX -I DIR [-I DIR ...] HEADER...
"""
import argparse
import os
import subprocess
import sys
import tempfile


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cc", required=True)
    ap.add_argument("--cxx", required=True)
    ap.add_argument("-I", dest="inc", action="append", default=[])
    ap.add_argument("headers", nargs="+")
    a = ap.parse_args()
    flags = ["-Wall", "-Wextra", "-pedantic", "-Werror", "-fsyntax-only"]
    incs = ["-I" + d for d in a.inc]
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for h in a.headers:
            for lang, compiler, std, ext in (("C99", a.cc, "-std=c99", ".c"), ("C++11", a.cxx, "-std=c++11", ".cpp")):
                src = os.path.join(tmp, "probe" + ext)
                with open(src, "w") as f:
                    f.write("#include <%s>\nint pt_probe_main(void);\nint pt_probe_main(void) { return 0; }\n" % h)
                r = subprocess.run([compiler, std] + flags + incs + [src], capture_output=True, text=True)
                if r.returncode != 0:
                    failures += 1
                    print("%s does not compile alone as %s:\n%s" % (h, lang, r.stderr))
    if failures:
        return 1
    print("headers ok: %d headers compile alone as C99 and C++11" % len(a.headers))
    return 0


if __name__ == "__main__":
    sys.exit(main())
