#!/usr/bin/env python3
"""ABI consistency: header declarations, version script, exported symbols.

Checks that
  * the PT_API functions declared in include/ are exactly the symbols in the
    version script's global sections, and exactly the library's exported
    symbols, each with the version node the script gives it;
  * the library exports nothing but pt_ symbols (cJSON stays private);
  * every public header is included by the umbrella powertrain.h;
  * no public header defines a struct body (handles are opaque);
  * the Python binding declares every exported function.
Exit status 1 with a list of differences on failure.

Usage: check_abi.py --include DIR --map FILE --lib FILE [--python FILE]
       check_abi.py --self-test --include DIR --map FILE --lib FILE
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

DECL = re.compile(r"\bPT_API\b[^;{}()]*?\b(pt_\w+)\s*\(", re.S)
STRUCT_BODY = re.compile(r"\bstruct\s+\w+\s*\{")


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def header_files(include_dir):
    out = []
    for root, _, files in os.walk(include_dir):
        for f in files:
            if f.endswith(".h") or f.endswith(".h.in"):
                out.append(os.path.join(root, f))
    return sorted(out)


def header_symbols(include_dir):
    syms = {}
    for path in header_files(include_dir):
        with open(path, encoding="utf-8") as f:
            text = strip_comments(f.read())
        for name in DECL.findall(text):
            syms[name] = os.path.relpath(path, include_dir)
    return syms


def map_symbols(map_path):
    with open(map_path, encoding="utf-8") as f:
        text = strip_comments(f.read())
    syms = {}
    for node, body in re.findall(r"(PT_[\w.]+)\s*\{(.*?)\}\s*[\w.]*\s*;", text, re.S):
        glob = re.search(r"global:(.*?)(local:|$)", body, re.S)
        if not glob:
            continue
        for name in re.findall(r"([A-Za-z_]\w*)\s*;", glob.group(1)):
            syms[name] = node
    return syms


def exported_symbols(lib_path):
    out = subprocess.run(["nm", "-D", "--defined-only", lib_path], check=True,
                         capture_output=True, text=True).stdout
    syms = {}
    for line in out.splitlines():
        parts = line.split()
        if len(parts) < 3 or parts[1] not in "TDBRVWi":
            continue
        name = parts[2]
        if "@" in name:
            base, _, node = name.partition("@")
            syms[base] = node.lstrip("@")
        elif not re.match(r"^PT_[\d.]+$", name):
            syms[name] = ""
    return syms


def python_declared(py_path):
    with open(py_path, encoding="utf-8") as f:
        return set(re.findall(r"""["'](pt_\w+)["']""", f.read()))


def check(include_dir, map_path, lib_path, py_path=None):
    problems = []
    hdr = header_symbols(include_dir)
    mp = map_symbols(map_path)
    lib = exported_symbols(lib_path)
    for name in sorted(set(hdr) - set(mp)):
        problems.append("declared in %s but missing from the version script: %s" % (hdr[name], name))
    for name in sorted(set(mp) - set(hdr)):
        problems.append("in the version script but declared in no header: %s" % name)
    for name in sorted(set(hdr) - set(lib)):
        problems.append("declared in %s but not exported by the library: %s" % (hdr[name], name))
    for name in sorted(set(lib) - set(hdr)):
        problems.append("exported by the library but declared in no header: %s" % name)
    for name in sorted(set(lib) & set(mp)):
        if lib[name] != mp[name]:
            problems.append("%s exported in node %r, version script says %r" % (name, lib[name], mp[name]))
    for name in sorted(lib):
        if not name.startswith("pt_"):
            problems.append("non-pt_ symbol exported: %s" % name)
    umbrella = os.path.join(include_dir, "powertrain.h")
    with open(umbrella, encoding="utf-8") as f:
        umbrella_text = f.read()
    for path in header_files(os.path.join(include_dir, "powertrain")):
        base = os.path.basename(path).replace(".h.in", ".h")
        if "<powertrain/%s>" % base not in umbrella_text:
            problems.append("powertrain.h does not include powertrain/%s" % base)
    for path in header_files(include_dir):
        with open(path, encoding="utf-8") as f:
            if STRUCT_BODY.search(strip_comments(f.read())):
                problems.append("public struct definition in %s (handles must be opaque)" % path)
    if py_path:
        declared = python_declared(py_path)
        for name in sorted(set(lib) - declared):
            problems.append("the Python binding does not declare %s" % name)
    return problems, len(hdr)


def self_test(include_dir, map_path, lib_path):
    """A function added to a header but not to the script must be caught."""
    tmp = tempfile.mkdtemp()
    try:
        copy = os.path.join(tmp, "include")
        shutil.copytree(include_dir, copy)
        with open(os.path.join(copy, "powertrain", "status.h"), "a", encoding="utf-8") as f:
            f.write("\nPT_API int pt_selftest_unlisted(void);\n")
        problems, _ = check(copy, map_path, lib_path)
        wanted = "declared in powertrain/status.h but missing from the version script: pt_selftest_unlisted"
        if wanted not in problems:
            print("self-test FAILED: the checker did not report an unlisted symbol")
            print("\n".join(problems))
            return 1
        print("self-test ok: an undeclared header symbol is reported")
        return 0
    finally:
        shutil.rmtree(tmp)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--include", required=True)
    ap.add_argument("--map", required=True)
    ap.add_argument("--lib", required=True)
    ap.add_argument("--python")
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return self_test(a.include, a.map, a.lib)
    problems, n = check(a.include, a.map, a.lib, a.python)
    if problems:
        print("\n".join(problems))
        return 1
    print("ABI ok: %d functions agree across headers, version script, library%s" %
          (n, " and Python binding" if a.python else ""))
    return 0


if __name__ == "__main__":
    sys.exit(main())
