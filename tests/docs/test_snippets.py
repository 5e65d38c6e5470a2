"""Every code block of the README and docs/ runs, so the docs cannot drift
from the library (issue 19 item 15):

- ```c blocks are compiled against the build's headers and library (a block
  without main() is wrapped in one) and run: exit 0; a ```c fragment block
  (an excerpt of a program the docs name, e.g. a callback) is not compiled,
  but every pt_ name in it must be the library's (declared in include/);
- ```python blocks run with the build's bindings: exit 0;
- ```json blocks are documents (one per line, or one per block) or fragments
  ("targets": ..., "control": ...): each is parsed, and checked by the
  library (`powertrain check`, or a fragment patched into a built-in vehicle
  and run);
- ```sh lines that call `powertrain` run with the build's tool in a scratch
  folder beside the source tree's examples and tests: exit 0 (lines with an
  upper-case placeholder such as VEHICLE.json are skipped, and listed).

docs/api.md is generated from the headers (its prototypes are checked by the
ABI suite) and left out."""
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
import unittest

ROOT = os.environ["PT_SOURCE_ROOT"]
CLI = os.environ["PT_CLI"]
DOCS = ["README.md"] + ["docs/" + f for f in sorted(os.listdir(os.path.join(ROOT, "docs")))
                        if f.endswith(".md") and f != "api.md"]
BLOCK = re.compile(r"^```([\w ]*)\n(.*?)^```$", re.S | re.M)


def blocks(lang):
    for doc in DOCS:
        with open(os.path.join(ROOT, doc), encoding="utf-8") as f:
            text = f.read()
        for m in BLOCK.finditer(text):
            if m.group(1) == lang:
                yield "%s:%d" % (doc, text[:m.start()].count("\n") + 1), m.group(2)


def scratch():
    """A scratch folder with the source tree's examples/ and tests/ in it."""
    d = tempfile.TemporaryDirectory()
    for sub in ("examples", "tests", "bindings"):
        os.symlink(os.path.join(ROOT, sub), os.path.join(d.name, sub))
    return d


class TestDocSnippets(unittest.TestCase):
    def test_blocks_closed(self):
        for doc in DOCS:
            with open(os.path.join(ROOT, doc), encoding="utf-8") as f:
                fences = [l for l in f.read().splitlines() if l.startswith("```")]
            self.assertEqual(len(fences) % 2, 0, "%s: a ``` block is not closed" % doc)
            # a fence opens with a language (or none) and closes bare: no "```c" where a close is due
            for k in range(1, len(fences), 2):
                self.assertEqual(fences[k], "```", "%s: fence %d should close a block" % (doc, k))

    def test_c_fragments_use_the_api(self):
        headers = ""
        for root, _, files in os.walk(os.path.join(ROOT, "include")):
            for f in files:
                if f.endswith((".h", ".h.in")):
                    with open(os.path.join(root, f), encoding="utf-8") as fh:
                        headers += fh.read()
        declared = set(re.findall(r"\b(pt_\w+|PT_\w+)\b", headers))
        n = 0
        for where, code in blocks("c fragment"):
            n += 1
            used = set(re.findall(r"\b(pt_\w+|PT_\w+)\b", code)) - {"pt_dp_t"}
            self.assertEqual(sorted(used - declared), [], "%s uses names the headers do not declare" % where)
        self.assertGreaterEqual(n, 1)

    def test_c(self):
        cc = shlex.split(os.environ.get("PT_CC", "cc"))
        n = 0
        with tempfile.TemporaryDirectory() as d:
            for where, code in blocks("c"):
                n += 1
                if "main(" not in code:
                    includes = "".join(l + "\n" for l in code.splitlines() if l.startswith("#include"))
                    body = "".join(l + "\n" for l in code.splitlines() if not l.startswith("#include"))
                    code = ("#include <stdio.h>\n#include <string.h>\n#include <powertrain.h>\n%s\nint main(void)\n{\n%s    return 0;\n}\n"
                            % (includes, body))
                src, exe = os.path.join(d, "s%d.c" % n), os.path.join(d, "s%d" % n)
                with open(src, "w") as f:
                    f.write(code)
                libdir = os.path.dirname(os.environ["PT_LIBRARY"])
                r = subprocess.run(cc + ["-std=c11", "-Wall", "-Werror", "-I" + os.path.join(ROOT, "include"),
                                         "-I" + os.environ["PT_BUILD_INCLUDE"], src, "-o", exe,
                                         os.environ["PT_LIBRARY"], "-Wl,-rpath," + libdir, "-lm"],
                                   capture_output=True, text=True)
                self.assertEqual(r.returncode, 0, "%s does not compile:\n%s\n%s" % (where, r.stderr, code))
                r = subprocess.run([exe], capture_output=True, text=True, cwd=ROOT, timeout=60)
                self.assertEqual(r.returncode, 0, "%s exits %d: %s" % (where, r.returncode, r.stderr))
        self.assertGreaterEqual(n, 3)

    NUMBER = r"-?\d+(?:\.\d+)?(?:e-?\d+)?"

    def claimed(self, code):
        """The outputs a block claims: for the k-th print() line of the block (each
        prints one line), the numbers of its `# 29 26 12` comment, if it has one."""
        out = []
        for line in (l for l in code.splitlines() if l.lstrip().startswith("print(")):
            m = re.match(r"\s*print\(.*\)\s*#\s*((?:%s\s*)+)$" % self.NUMBER, line)
            out.append(m.group(1).split() if m else None)
        return out

    def test_python(self):
        """Each block runs; a printed line whose comment gives its values prints them
        (to the digits the comment gives: 12.5 means [12.45, 12.55])."""
        n = claims = 0
        for where, code in blocks("python"):
            n += 1
            r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=300)
            self.assertEqual(r.returncode, 0, "%s:\n%s" % (where, r.stderr[-2000:]))
            printed = r.stdout.splitlines()
            for k, want in enumerate(self.claimed(code)):
                if want is None:
                    continue
                got = re.findall(self.NUMBER, printed[k])
                self.assertEqual(len(got), len(want), "%s: prints %r where the doc says %s" % (where, printed[k], want))
                for w, g in zip(want, got):
                    half = 0.5 * 10.0 ** -(len(w.split(".")[1]) if "." in w else 0)
                    self.assertLessEqual(abs(float(g) - float(w)), half, "%s: prints %s where the doc says %s" % (where, got, want))
                claims += 1
        self.assertGreaterEqual(n, 2)
        self.assertGreaterEqual(claims, 1)

    def check_document(self, where, doc, d):
        path = os.path.join(d, "doc.json")
        with open(path, "w") as f:
            json.dump(doc, f)
        r = subprocess.run([CLI, "check", path], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, "%s: %s" % (where, r.stderr))

    def test_json(self):
        """Documents are checked; a "targets" or "control" fragment is patched into
        a built-in vehicle (an inline document, as the CLI takes it) and run."""
        n = 0
        with tempfile.TemporaryDirectory() as d:
            for where, text in blocks("json"):
                text = text.strip()
                if text.startswith('"'):
                    frag = json.loads("{" + text + "}")
                    key = next(iter(frag))
                    host = "paper001_tmed_phev" if key == "control" else "paper000_ev"
                    doc = json.dumps({"builtin": host, key: frag[key]})
                    cmd = ["perf", doc] if key == "targets" else ["cycle", doc, "--cycle", "UDDS"]
                    r = subprocess.run([CLI] + cmd, capture_output=True, text=True)
                    self.assertEqual(r.returncode, 0, "%s: %s" % (where, r.stderr))
                    n += 1
                    continue
                try:
                    docs = [json.loads(text)]
                except json.JSONDecodeError:
                    docs = [json.loads(line) for line in text.splitlines()]  # one document per line
                for doc in docs:
                    n += 1
                    if doc.get("type") in ("cycle", "engine", "powertrain", "vehicle", "motor", "battery"):
                        self.check_document(where, doc, d)
                    else:  # the CLI's envelope (docs/cli.md): its shape
                        self.assertEqual(set(doc), {"ok", "command", "input", "result", "warnings"}, where)
        self.assertGreaterEqual(n, 8)

    def test_sh(self):
        """The tool's lines of the ```sh blocks, in order per block (a later line may read
        what an earlier one wrote), with `powertrain` the build's tool."""
        ran, skipped = 0, []
        env = dict(os.environ, PATH=os.path.dirname(CLI) + os.pathsep + os.environ["PATH"])
        for where, code in blocks("sh"):
            with scratch() as d:
                for line in code.replace("\\\n", " ").splitlines():
                    cmd = line.split("#")[0].strip()
                    cmd = re.sub(r"^(\./)?build/examples/powertrain\b", "powertrain", cmd)
                    if not cmd.startswith("powertrain "):
                        continue
                    if re.search(r"\b[A-Z][A-Z_]+\.(json|csv)\b|\bFILE\b|\bNAME\b|my_trace", cmd):
                        skipped.append((where, cmd))
                        continue
                    r = subprocess.run(cmd, shell=True, capture_output=True, text=True, cwd=d, env=env, timeout=600)
                    self.assertEqual(r.returncode, 0, "%s: %s\n%s" % (where, cmd, r.stderr[-2000:]))
                    ran += 1
        print("ran %d tool lines; skipped (placeholders): %s" % (ran, skipped), file=sys.stderr)
        self.assertGreaterEqual(ran, 15)


if __name__ == "__main__":
    unittest.main()
