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


P2 = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "powertrains", "p2_simple.json")


class TestCliDp(unittest.TestCase):
    """powertrain dp: the built-in DP model and ECMS."""

    def test_dp_json(self):
        r = run("dp", P2, "--cycle", "UDDS", "--json", "--soc-points", "61", "--split-points", "11",
                "--soc-min", "0.4", "--soc-max", "0.8", "--soc0", "0.6", "--trajectory")
        self.assertEqual(r.returncode, 0, r.stderr)
        j = json.loads(r.stdout)
        self.assertTrue(j["ok"])
        self.assertEqual(j["method"], "dp")
        self.assertEqual(j["stages"], 1369)
        self.assertEqual(j["controls"], 55)
        self.assertGreater(j["fuel_kg"], 0.1)
        self.assertAlmostEqual(j["fuel_kg"], j["fuel_g"] / 1000, places=12)
        # the final window: SOC_0 within half a grid step (0.4 / 60 / 2)
        self.assertLessEqual(abs(j["soc_final"] - 0.6), 0.2 / 60 + 1e-12)
        self.assertGreater(j["solve_time_s"], 0)
        self.assertEqual(len(j["soc"]), 1370)
        self.assertEqual(len(j["gear"]), 1369)
        self.assertAlmostEqual(sum(j["step_fuel_g"]), j["fuel_g"], places=9)
        self.assertEqual(r.stderr, "")  # no progress when stderr is not a terminal

    def test_threads_identical_and_table(self):
        a = json.loads(run("dp", P2, "--cycle", "HWFET", "--json", "--soc-points", "401", "--threads", "1").stdout)
        b = json.loads(run("dp", P2, "--cycle", "HWFET", "--json", "--soc-points", "401", "--threads", "2").stdout)
        self.assertEqual(a["fuel_g"], b["fuel_g"])
        self.assertEqual(a["soc_final"], b["soc_final"])
        r = run("dp", P2, "--cycle", "HWFET")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stdout, r"^DP on HWFET .*\n  fuel +\d+\.?\d* g")

    def test_ecms(self):
        r = run("dp", P2, "--cycle", "UDDS", "--ecms", "--json", "--soc-min", "0.4", "--soc-max", "0.8")
        self.assertEqual(r.returncode, 0, r.stderr)
        j = json.loads(r.stdout)
        self.assertEqual(j["method"], "ecms")
        self.assertLessEqual(abs(j["soc_final"] - 0.6), 0.002)
        self.assertGreater(j["equivalence_factor"], 1)
        d = json.loads(run("dp", P2, "--cycle", "UDDS", "--json", "--soc-min", "0.4", "--soc-max", "0.8").stdout)
        self.assertLessEqual(d["fuel_g"], j["fuel_g"])

    def test_infeasible_and_usage(self):
        with tempfile.TemporaryDirectory() as d:
            cyc = os.path.join(d, "short.csv")
            with open(cyc, "w") as f:
                f.write("time_s,speed_kmh\n0,0\n30,40\n60,0\n")
            r = run("dp", P2, "--cycle", cyc, "--soc-min", "0.4", "--soc-max", "0.8", "--soc0", "0.45",
                    "--final-min", "0.79", "--final-max", "0.8")
            self.assertEqual(r.returncode, 1)
            self.assertRegex(r.stderr, r"^powertrain: dpmodel: dp: infeasible: from x_0 = 0.45 the final window "
                                       r"cannot be reached .*; stage 0 \(t = 0 s\), reason 0 \(feasible\)\n$")
            j = json.loads(run("dp", P2, "--cycle", cyc, "--json", "--soc0", "0.45", "--soc-min", "0.4",
                               "--final-min", "0.79", "--final-max", "0.8").stdout)
            self.assertFalse(j["ok"])
            self.assertEqual(j["status"], "PT_E_INFEASIBLE")
        self.assertEqual(run("dp", P2).returncode, 2)
        self.assertEqual(run("dp", P2, "--cycle", "UDDS", "--soc-points", "many").returncode, 2)
        self.assertEqual(run("dp", P2, "--cycle", "UDDS", "--frobnicate").returncode, 2)
        r = run("dp", P2, "--cycle", "NOSUCH")
        self.assertEqual(r.returncode, 1)
        r = run("dp", P2, "--cycle", "UDDS", "--soc-points", "1")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stderr, "powertrain: PT_DPM_SOC_POINTS: expected an integer in [2, 100000], got 1\n")


if __name__ == "__main__":
    unittest.main()
