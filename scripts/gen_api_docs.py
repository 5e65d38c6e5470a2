#!/usr/bin/env python3
"""Write the API reference (docs/api.md) from the public headers' doc comments.

Usage: gen_api_docs.py INCLUDE_DIR OUTPUT.md      write it
       gen_api_docs.py INCLUDE_DIR OUTPUT.md --check   exit 1 if OUTPUT.md is stale
"""
import os
import re
import sys

BLOCK = re.compile(r"/\*\*(.*?)\*/\s*(.*?)(?=;|\{|/\*\*|#define|$)", re.S)


def clean(comment):
    lines = []
    for line in comment.splitlines():
        line = re.sub(r"^\s*\* ?", "", line).rstrip()
        lines.append(line)
    text = "\n".join(lines).strip()
    text = re.sub(r"@param\[(in|out|in,out)\]\s+(\S+)", r"- `\2` (\1):", text)
    text = re.sub(r"@param\s+(\S+)", r"- `\1`:", text)
    text = text.replace("@return", "**Returns**").replace("@since", "*Since*")
    text = re.sub(r"@file\s+\S+", "", text)
    text = re.sub(r"@brief\s+", "", text)
    return text.strip()


def header_section(path, rel):
    with open(path, encoding="utf-8") as f:
        src = f.read()
    out = ["## `%s`" % rel, ""]
    first = True
    for m in BLOCK.finditer(src):
        doc, decl = clean(m.group(1)), " ".join(m.group(2).split())
        if first:
            out += [doc, ""]
            first = False
            continue
        if not decl:
            continue
        name = re.search(r"\b(pt_\w+|PT_\w+)\s*\(", decl) or re.search(r"\b(pt_\w+|PT_\w+)\b", decl)
        title = name.group(1) if name else decl[:40]
        out += ["### `%s`" % title, "", "```c", decl.rstrip("{ ").strip() + (";" if "(" in decl else ""), "```", "",
                doc, ""]
    return out


def render(include_dir):
    lines = ["# API reference", "",
             "Generated from the doc comments of the public headers by `scripts/gen_api_docs.py`; "
             "the `abi` test suite fails when this file is out of date. The conventions that hold for "
             "every function (status codes, ownership, threads, units) are in `include/powertrain.h` "
             "and [design.md](design.md).", ""]
    headers = [os.path.join(include_dir, "powertrain.h")]
    sub = os.path.join(include_dir, "powertrain")
    headers += sorted(os.path.join(sub, f) for f in os.listdir(sub) if f.endswith(".h") or f.endswith(".h.in"))
    for h in headers:
        rel = os.path.relpath(h, include_dir).replace(".h.in", ".h")
        lines += header_section(h, rel)
    return "\n".join(lines).rstrip() + "\n"


def main():
    include_dir, out = sys.argv[1], sys.argv[2]
    text = render(include_dir)
    if "--check" in sys.argv:
        try:
            with open(out, encoding="utf-8") as f:
                current = f.read()
        except OSError:
            current = ""
        if current != text:
            print("%s is out of date: run scripts/gen_api_docs.py %s %s" % (out, include_dir, out))
            return 1
        print("API reference up to date (%d lines)" % text.count("\n"))
        return 0
    with open(out, "w", encoding="utf-8") as f:
        f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
