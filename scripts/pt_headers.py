"""The public headers, parsed: doc comments and the PT_API declarations.

One parser for the tools that read include/: gen_api_docs.py (docs/api.md),
gen_python_sigs.py (the Python binding's signatures) and tests/abi/check_abi.py.
It reads the declarations as this project writes them (one parameter list per
PT_API function, no macros in types), not arbitrary C.
"""
import collections
import os
import re

BLOCK = re.compile(r"/\*\*(.*?)\*/\s*(#define \w+_LIST\(X\)|.*?(?=;|\{|/\*\*|#define|$))", re.S)
XLIST = re.compile(r"^#define (PT_\w+_LIST)\(X\)((?:.*\\\n)*.*)$", re.M)
DECL = re.compile(r"\bPT_API\b([^;{}]*?\b(pt_\w+)\s*\(([^;{}]*?)\))\s*;", re.S)
HANDLE = re.compile(r"\btypedef\s+struct\s+(pt_\w+)\s+(pt_\w+)\s*;")
ENUM = re.compile(r"\btypedef\s+enum\s+\w*\s*\{[^}]*\}\s*(pt_\w+)\s*;", re.S)
FNPTR = re.compile(r"\btypedef\s+([^;(){}]+?)\(\s*\*\s*(pt_\w+)\s*\)\s*\(([^;{}]*?)\)\s*;", re.S)
FIXED = {"double", "int32_t", "uint32_t", "int64_t", "size_t", "char", "void"}  # conventions.md, rule 9

# A C type with its qualifiers dropped: `base` and the number of `*`.
CType = collections.namedtuple("CType", "base depth text")
Param = collections.namedtuple("Param", "ctype name")
Function = collections.namedtuple("Function", "name ret params header decl")


def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def header_paths(include_dir):
    """powertrain.h, then the headers under powertrain/ in name order."""
    sub = os.path.join(include_dir, "powertrain")
    return [os.path.join(include_dir, "powertrain.h")] + sorted(
        os.path.join(sub, f) for f in os.listdir(sub) if f.endswith(".h") or f.endswith(".h.in"))


def clean_doc(comment):
    """A doc comment as Markdown: leading stars gone, @param and friends spelled out."""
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


def split_args(text):
    """The arguments of one X(...) entry: strings joined ("a" "b" -> a b), the rest as written."""
    args, cur, depth, i = [], "", 0, 0
    while i < len(text):
        c = text[i]
        if c == '"':
            j = i + 1
            while text[j] != '"':
                j += 2 if text[j] == "\\" else 1
            cur += text[i:j + 1]
            i = j + 1
            continue
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
        if c == "," and depth == 0:
            args.append(cur.strip())
            cur = ""
        else:
            cur += c
        i += 1
    args.append(cur.strip())
    out = []
    for a in args:
        if a.startswith('"'):
            a = "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', a)).replace('\\"', '"')
        out.append(" ".join(a.split()))
    return out


def x_lists(src):
    """{LIST_NAME: [entry args, ...]} of every `#define PT_..._LIST(X)` X-macro list."""
    lists = {}
    for m in XLIST.finditer(src):
        body = m.group(2).replace("\\\n", " ")
        entries, i = [], 0
        while True:
            i = body.find("X(", i)
            if i < 0:
                break
            depth, j = 0, i + 1
            while True:
                if body[j] == '"':
                    j += 1
                    while body[j] != '"':
                        j += 2 if body[j] == "\\" else 1
                elif body[j] == "(":
                    depth += 1
                elif body[j] == ")":
                    depth -= 1
                    if depth == 0:
                        break
                j += 1
            entries.append(split_args(body[i + 2:j]))
            i = j + 1
        lists[m.group(1)] = entries
    return lists


def doc_blocks(src):
    """(cleaned doc comment, the declaration that follows it on one line) in order."""
    for m in BLOCK.finditer(src):
        yield clean_doc(m.group(1)), " ".join(m.group(2).split())


def parse_type(text):
    """`const pt_cycle *const *` -> CType("pt_cycle", 2, ...)."""
    words = re.findall(r"\w+|\*", text)
    base = [w for w in words if w not in ("const", "*", "struct", "enum")]
    if len(base) != 1:
        raise ValueError("cannot read the C type %r" % text)
    return CType(base[0], words.count("*"), " ".join(text.split()))


def parse_params(text):
    """A parameter list (without its parentheses) as [Param]."""
    text = " ".join(text.split())
    if text in ("", "void"):
        return []
    out = []
    for p in text.split(","):
        m = re.match(r"^(.*?[\s*])(\w+)$", p.strip())
        if not m:
            raise ValueError("cannot read the parameter %r" % p)
        out.append(Param(parse_type(m.group(1)), m.group(2)))
    return out


class Api:
    """Every PT_API function of the headers under include_dir (in header order),
    the opaque handle types, the enums and the callback typedefs."""

    def __init__(self, include_dir):
        self.functions = collections.OrderedDict()
        self.handles, self.enums, self.callbacks = [], set(), collections.OrderedDict()
        for path in header_paths(include_dir):
            rel = os.path.relpath(path, include_dir).replace(".h.in", ".h")
            with open(path, encoding="utf-8") as f:
                text = strip_comments(f.read())
            self.handles += [name for tag, name in HANDLE.findall(text) if tag == name]
            self.enums.update(ENUM.findall(text))
            for ret, name, params in FNPTR.findall(text):
                self.callbacks[name] = Function(name, parse_type(ret), parse_params(params), rel, None)
            for m in DECL.finditer(text):
                decl, name, params = " ".join(m.group(1).split()), m.group(2), m.group(3)
                ret = parse_type(decl[:decl.index(name)])
                self.functions[name] = Function(name, ret, parse_params(params), rel, decl)
        self.handles.sort()
        for f in list(self.functions.values()) + list(self.callbacks.values()):
            for t in [f.ret] + [p.ctype for p in f.params]:
                try:
                    self.kind(t)  # every type must be one we know
                except ValueError as e:
                    raise ValueError("%s (%s): %s" % (f.name, f.header, e)) from None

    def kind(self, ctype):
        """'scalar', 'handle', 'enum' or 'callback' for the base of a CType."""
        if ctype.base in FIXED:
            return "scalar"
        if ctype.base in self.handles:
            return "handle"
        if ctype.base in self.enums:
            return "enum"
        if ctype.base in self.callbacks:
            return "callback"
        raise ValueError("unknown C type %r (not a fixed-width scalar, handle, enum or callback)" % ctype.text)


def write_or_check(argv, render, summary):
    """The main() of a file generated from the headers: `SCRIPT INCLUDE_DIR OUT`
    writes OUT = render(INCLUDE_DIR); with --check, exit status 1 if OUT differs.
    summary(text) is the line printed when OUT is current."""
    include_dir, out = argv[1], argv[2]
    text = render(include_dir)
    if "--check" not in argv:
        with open(out, "w", encoding="utf-8") as f:
            f.write(text)
        return 0
    try:
        with open(out, encoding="utf-8") as f:
            current = f.read()
    except OSError:
        current = ""
    if current != text:
        print("%s is out of date: run scripts/%s %s %s" % (out, os.path.basename(argv[0]), include_dir, out))
        return 1
    print(summary(text))
    return 0
