#!/usr/bin/env python3
"""Write the API reference (docs/api.md) from the public headers' doc comments.

Usage: gen_api_docs.py INCLUDE_DIR OUTPUT.md      write it
       gen_api_docs.py INCLUDE_DIR OUTPUT.md --check   exit 1 if OUTPUT.md is stale
"""
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import pt_headers  # noqa: E402


def list_table(name, entries):
    """An X-macro list as a Markdown table, one row per entry."""
    if entries and len(entries[0]) == 9:  # X(ENUM, value, "name", "unit", lo, hi, flags, default, "doc")
        rows = ["| constant | value | name | unit | bounds | flags | default | doc |", "|---|---|---|---|---|---|---|---|"]
        for e, v, key, unit, lo, hi, flags, default, doc in entries:
            lo_open = "PT_PARAM_LO_OPEN" in flags
            bounds = "%s%s, %s]" % ("(" if lo_open else "[", lo.replace("PT_PARAM_INF", "inf"), hi.replace("PT_PARAM_INF", "inf"))
            flags = ", ".join(f.replace("PT_PARAM_", "").lower() for f in flags.split("|") if f.strip() != "0")
            default = "derived" if default == "PT_PARAM_AUTO" else default
            rows.append("| `%s` | %s | `%s` | %s | %s | %s | %s | %s |" % (e, v, key, unit, bounds, flags.replace(" ", ""),
                                                                       default, doc.replace("|", "\\|")))
    else:  # X(ENUM, value, "name", "unit", "doc"), and the status and family lists
        heads = {3: ["constant", "value", "description"], 4: ["constant", "value", "name", "doc"],
                 5: ["constant", "value", "name", "unit", "doc"]}
        if name == "PT_PARAM_FAMILY_LIST":
            heads[5] = ["constant", "value", "name", "what", "setter"]
        cols = heads[len(entries[0])]
        rows = ["| %s |" % " | ".join(cols), "|%s" % ("---|" * len(cols))]
        for e in entries:
            cells = ["`%s`" % e[0], e[1]] + ["`%s`" % x if x and k == 0 and len(e) > 3 else x
                                              for k, x in enumerate(e[2:])]
            rows.append("| %s |" % " | ".join(c.replace("|", "\\|") for c in cells))
    return ["### `%s`" % name, ""] + rows + [""]


def header_section(path, rel):
    with open(path, encoding="utf-8") as f:
        src = f.read()
    lists = pt_headers.x_lists(src)
    out = ["## `%s`" % rel, ""]
    first = True
    for doc, decl in pt_headers.doc_blocks(src):
        if first:
            out += [doc, ""]
            first = False
            continue
        if decl.startswith("#define ") and decl.split()[1].split("(")[0] in lists:
            name = decl.split()[1].split("(")[0]
            out += list_table(name, lists[name]) + [doc, ""]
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
    for h in pt_headers.header_paths(include_dir):
        rel = os.path.relpath(h, include_dir).replace(".h.in", ".h")
        lines += header_section(h, rel)
    return "\n".join(lines).rstrip() + "\n"


def main():
    return pt_headers.write_or_check(sys.argv, render,
                                     lambda text: "API reference up to date (%d lines)" % text.count("\n"))


if __name__ == "__main__":
    sys.exit(main())
