"""The powertrain command-line tool: exit codes, messages, --json output."""
import json
import os
import subprocess
import tempfile
import unittest

CLI = os.environ["PT_CLI"]


def run(*args):
    return subprocess.run([CLI] + list(args), capture_output=True, text=True)


class TestCli(unittest.TestCase):
    def test_version(self):
        r = run("--version")
        self.assertEqual(r.returncode, 0)
        self.assertRegex(r.stdout, r"^powertrain \d+\.\d+\.\d+\n$")
        j = json.loads(run("--version", "--json").stdout)
        self.assertEqual(j["version_number"] // 10000, 0)

    def test_list_json(self):
        r = run("list", "--json")
        self.assertEqual(r.returncode, 0)
        j = json.loads(r.stdout)
        self.assertIsInstance(j["builtins"], list)
        for e in j["builtins"]:
            self.assertEqual(set(e), {"kind", "name", "summary"})

    def test_demo_runs(self):
        r = run()
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("libpowertrain", r.stdout)

    def test_check_good_and_bad(self):
        with tempfile.TemporaryDirectory() as d:
            good = os.path.join(d, "good.json")
            bad = os.path.join(d, "bad.json")
            with open(good, "w") as f:
                f.write('{"type": "table1d", "x": [0, 1], "y": [2, 3]}')
            with open(bad, "w") as f:
                f.write('{"type": "table1d", "x": [0, 1], "y": [2, 3], "extrapoltion": "clamp"}')
            r = run("check", good)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stdout, good + ": ok: table1d: 2 points, x in [0, 1], clamp outside\n")
            r = run("check", bad)
            self.assertEqual(r.returncode, 1)
            self.assertEqual(r.stderr, "powertrain: %s: /extrapoltion: unknown key (did you mean \"extrapolation\"?)\n" % bad)
            j = json.loads(run("check", "--json", good, bad).stdout)
            self.assertFalse(j["ok"])
            self.assertEqual([f["ok"] for f in j["files"]], [True, False])
            self.assertEqual(j["files"][1]["status"], "PT_E_SCHEMA")

    def test_check_missing_file(self):
        r = run("check", "/nonexistent/x.json")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stderr, "powertrain: /nonexistent/x.json: cannot open: No such file or directory\n")

    def test_unknown_type(self):
        with tempfile.NamedTemporaryFile("w", suffix=".json", delete=False) as f:
            f.write('{"type": "spaceship"}')
        try:
            r = run("check", f.name)
            self.assertEqual(r.returncode, 1)
            self.assertIn('/type: expected one of "table1d", "table2d"', r.stderr)
            self.assertIn('got "spaceship"', r.stderr)
        finally:
            os.unlink(f.name)

    def test_check_cycle_csv(self):
        with tempfile.TemporaryDirectory() as d:
            good = os.path.join(d, "ramp.csv")
            bad = os.path.join(d, "bad.csv")
            with open(good, "w") as f:
                f.write("time_s,speed_kmh\n0,0\n10,36\n20,0\n")
            with open(bad, "w") as f:
                f.write("time_s,speed_kmh\n0,0\n10,-36\n")
            r = run("check", good)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stdout, good + ': ok: cycle "ramp": 21 samples at 1 s, 20 s, 0.1 km, max 36 km/h, '
                             'mean 18 km/h, idle 9.5 %\n')
            r = run("check", bad)
            self.assertEqual(r.returncode, 1)
            self.assertEqual(r.stderr, "powertrain: %s:3: speed_kmh: expected a finite number >= 0, got -36\n" % bad)

    def test_usage(self):
        r = run("frobnicate")
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown command", r.stderr)


if __name__ == "__main__":
    unittest.main()
