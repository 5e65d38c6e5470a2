"""The powertrain command-line tool: exit codes, messages, --json output."""
import math
import json
import os
import subprocess
import tempfile
import unittest

CLI = os.environ["PT_CLI"]


def run(*args):
    return subprocess.run([CLI] + list(args), capture_output=True, text=True)


def envelope(r):
    """The --json envelope every command prints (docs/cli.md): "ok",
    "command", "input", "result", "warnings"; on failure "error" (status,
    message, context) in place of "input" and "result"."""
    j = json.loads(r.stdout)
    if "error" in j:
        assert set(j) == {"ok", "command", "error", "warnings"}, sorted(j)
        assert j["ok"] is False and set(j["error"]) <= {"status", "message", "context"}, j
    else:
        assert set(j) == {"ok", "command", "input", "result", "warnings"}, sorted(j)
    assert isinstance(j["command"], str) and isinstance(j["warnings"], list)
    return j


def result(r):
    """The result of a --json run that succeeded."""
    j = envelope(r)
    assert j["ok"] is True, r.stdout
    return j["result"]


def error(r):
    """The error of a --json run that failed."""
    return envelope(r)["error"]


class TestCli(unittest.TestCase):
    def test_version(self):
        r = run("--version")
        self.assertEqual(r.returncode, 0)
        self.assertRegex(r.stdout, r"^powertrain \d+\.\d+\.\d+\n$")
        j = result(run("--version", "--json"))
        self.assertEqual(j["version_number"] // 10000, 0)

    def test_list_json(self):
        r = run("list", "--json")
        self.assertEqual(r.returncode, 0)
        j = result(r)
        self.assertIsInstance(j["builtins"], list)
        for e in j["builtins"]:
            self.assertEqual(set(e), {"kind", "name", "summary"})

    def test_help_per_command(self):
        # COMMAND --help: that command's usage on stdout, exit 0
        for cmd in ("list", "check", "show", "perf", "sim", "cycle", "dp", "sweep"):
            r = run(cmd, "--help")
            self.assertEqual(r.returncode, 0, cmd)
            self.assertTrue(r.stdout.startswith("usage: powertrain "), (cmd, r.stdout))
            self.assertEqual(r.stderr, "")
        # an unknown option names itself
        r = run("cycle", "paper000_ice", "--cycle", "UDDS", "--soc", "0.6")
        self.assertEqual(r.returncode, 2)
        self.assertTrue(r.stderr.startswith("powertrain cycle: unknown option '--soc'\n"), r.stderr)
        r = run("sim", "paper000_ice", "--cycle", "UDDS", "--bogus")
        self.assertEqual(r.returncode, 2)
        self.assertTrue(r.stderr.startswith("powertrain sim: unknown option '--bogus'\n"), r.stderr)

    def test_check_and_show_builtins(self):
        r = run("check", "paper000_hev", "UDDS")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertTrue(r.stdout.startswith('paper000_hev: ok: powertrain "paper 000 HEV": torque_coupled'))
        self.assertIn('UDDS: ok: cycle "UDDS"', r.stdout)
        r = run("show", "gearbox_2speed_paper000")
        self.assertEqual(r.returncode, 0)
        self.assertEqual(json.loads(r.stdout)["type"], "gearbox")  # without --json: the document itself
        r = run("show", "nope")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stderr, 'powertrain show: no built-in entry named "nope" (powertrain list shows them)\n')
        with tempfile.TemporaryDirectory() as d:  # what show prints, check reads back
            path = os.path.join(d, "p.json")
            with open(path, "w") as f:
                f.write(run("show", "paper000_ev").stdout)
            self.assertEqual(run("check", path).returncode, 0)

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
            e = envelope(run("check", "--json", good, bad))
            self.assertFalse(e["ok"])  # a file failed: the envelope says so, the result names which
            j = e["result"]
            self.assertEqual([f["ok"] for f in j["files"]], [True, False])
            self.assertEqual(j["files"][1]["status"], "PT_E_SCHEMA")

    def test_check_warnings(self):
        """A plausible-looking unit mistake is accepted (exit 0) and warned about after the description."""
        with tempfile.TemporaryDirectory() as d:
            light = os.path.join(d, "light.json")
            good = os.path.join(VEHICLES, "paper000_ev.json")
            with open(light, "w") as f:
                f.write('{"type": "vehicle", "mass_kg": 1.7, "wheel_radius_m": 0.32, "drag_coefficient": 0.3, '
                        '"frontal_area_m2": 2.2, "rolling_resistance_coefficient": 0.01}')
            r = run("check", light)
            self.assertEqual(r.returncode, 0, r.stderr)
            lines = r.stdout.splitlines()
            self.assertTrue(lines[0].startswith(light + ": ok: vehicle: wheeled, 1.7 kg"), lines[0])
            self.assertEqual(lines[1:], ["warning: /mass_kg: 1.7 kg: t given as kg?"])
            self.assertEqual(r.stderr, "")
            e = envelope(run("check", "--json", light, good))
            self.assertTrue(e["ok"])
            self.assertEqual([(w["source"], w["pointer"]) for w in e["warnings"]], [(light, "/mass_kg")])
            j = e["result"]
            self.assertEqual(j["warning_count"], 1)
            self.assertEqual([f["warning_count"] for f in j["files"]], [1, 0])
            self.assertEqual(j["files"][0]["warnings"], ["/mass_kg: 1.7 kg: t given as kg?"])
            self.assertEqual(j["files"][1]["warnings"], [])
            r = run("check", good)
            self.assertNotIn("warning", r.stdout)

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
            self.assertEqual(r.stderr, "powertrain: %s:3: speed_kmh: expected a number in [0, 720], got -36\n" % bad)

    def test_usage(self):
        r = run("frobnicate")
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown command", r.stderr)


VEHICLES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "vehicles")


class TestCliPerf(unittest.TestCase):
    """powertrain perf: tables per mode, --json, --mode, exit codes."""

    def test_table(self):
        r = run("perf", os.path.join(VEHICLES, "paper000_hev.json"))
        self.assertEqual(r.returncode, 0, r.stderr)
        for mode in ("electric mode", "engine mode", "hybrid mode"):
            self.assertIn(mode, r.stdout)
        self.assertRegex(r.stdout, r"top speed\s+130\.77 km/h\s+gear 2, limit motor_speed")
        self.assertIn("hint estimate, i1 <= adhesion bound: 3.5 <= 1.5682 -, margin -1.9318 -", r.stdout)
        self.assertIn("checks against the targets (0 failed; 2 of paper 000's estimates missed, hints only)", r.stdout)

    def test_json_per_mode(self):
        r = run("perf", "--json", os.path.join(VEHICLES, "paper000_ice.json"))
        self.assertEqual(r.returncode, 0, r.stderr)
        j = result(r)
        self.assertEqual([m["mode"] for m in j["modes"]], ["engine"])
        m = j["modes"][0]
        for key in ("top_speed_kmh", "max_grade_pct", "accel_0_100_s", "top_speed_limit", "max_grade_limit"):
            self.assertIn(key, m)
        self.assertEqual(m["top_speed_gear"], 5)
        self.assertEqual(m["top_speed_limit"], "power")
        self.assertEqual(len(m["accel_shift_speeds_kmh"]), 2)
        self.assertEqual(j["failures"], sum(1 for c in j["checks"] if not c["ok"] and c["kind"] == "simulated"))
        self.assertEqual(j["estimate_failures"], sum(1 for c in j["checks"] if not c["ok"] and c["kind"] == "estimate"))

    def test_mode_option(self):
        r = run("perf", "--json", os.path.join(VEHICLES, "paper000_hev.json"), "--mode", "hybrid")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual([m["mode"] for m in result(r)["modes"]], ["hybrid"])
        r = run("perf", os.path.join(VEHICLES, "paper000_ev.json"), "--mode", "engine")
        self.assertEqual(r.returncode, 1)
        self.assertIn("this powertrain has no engine mode", r.stderr)
        r = run("perf", os.path.join(VEHICLES, "paper000_ev.json"), "--mode", "steam")
        self.assertEqual(r.returncode, 2)
        self.assertIn("unknown mode 'steam'", r.stderr)

    def test_planetary(self):
        # paper 002's tracked hybrid: electric (carrier locked) and hybrid, no engine-only mode
        path = os.path.join(VEHICLES, "paper002_hetv.json")
        r = run("perf", path)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("electric mode", r.stdout)
        self.assertIn("hybrid mode", r.stdout)
        self.assertNotIn("engine mode", r.stdout)
        self.assertNotIn("matching", r.stdout)
        j = result(run("perf", "--json", path))
        self.assertEqual(j["architecture"], "planetary")
        self.assertEqual([m["mode"] for m in j["modes"]], ["electric", "hybrid"])
        e, h = j["modes"]
        # electric: every gear ends at the motor's 6000 rpm, w_sun = -k w_ring (eq. 18):
        # v = w_max r / (k motor_ratio output_ratio)
        v = 6000 * math.pi / 30 * 0.26 / (2.546 * 8 * 4) * 3.6
        for x in e["gear_speed_limit_kmh"]:
            self.assertAlmostEqual(x, v, places=9)
        self.assertEqual(e["top_speed_limit"], "motor_speed")
        self.assertAlmostEqual(e["top_speed_kmh"], v, places=9)
        # hybrid: the gears cover higher speeds in turn (eq. 20), top speed by power
        lim = h["gear_speed_limit_kmh"]
        self.assertEqual(lim, sorted(lim))
        self.assertEqual(h["top_speed_limit"], "power")
        self.assertLess(h["top_speed_kmh"], lim[-1])
        self.assertGreater(h["max_grade_pct"], 0)
        r = run("perf", path, "--mode", "engine")
        self.assertEqual(r.returncode, 1)
        self.assertIn("this powertrain has no engine mode", r.stderr)

    def test_ignore_adhesion(self):
        r = run("perf", "--json", "--ignore-adhesion", os.path.join(VEHICLES, "paper000_ev.json"))
        m = result(r)["modes"][0]
        self.assertIsNone(m["max_grade_pct"])  # D > sqrt(1 + f^2) in 1st gear: any grade
        self.assertEqual(m["max_grade_limit"], "none")
        self.assertEqual(m["max_grade_deg"], 90)

    def test_bad_files(self):
        r = run("perf")
        self.assertEqual(r.returncode, 2)
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(VEHICLES, "paper000_ev.json")) as f:
                doc = json.load(f)
            doc["targets"] = {"top_speed_kmh": 150, "max_grade": 30}
            bad = os.path.join(d, "bad.json")
            with open(bad, "w") as f:
                json.dump(doc, f)
            r = run("perf", bad)
            self.assertEqual(r.returncode, 1)
            self.assertEqual(r.stderr, "powertrain: %s: /targets/max_grade: unknown key (expected one of: "
                             "top_speed_kmh, max_grade_pct, grade_speed_kmh, accel_0_100_s, accel_from_kmh, "
                             "accel_to_kmh, shift_time_s)\n" % bad)
            r = run("perf", "--json", bad)
            self.assertEqual(error(r)["status"], "PT_E_SCHEMA")
            r = run("perf", os.path.join(d, "missing.json"))
            self.assertEqual(r.returncode, 1)
class TestCliSim(unittest.TestCase):
    """powertrain sim: forward simulation of a whole cycle."""

    DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "powertrains")

    def test_sim_json(self):
        r = run("sim", os.path.join(self.DATA, "p2_simple.json"), "--cycle", "UDDS", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        d = result(r)
        self.assertEqual(d["cycle"], "UDDS")
        self.assertLess(d["speed_rms_error_kmh"], 1.0)
        self.assertGreater(d["fuel_kg"], 0.0)
        self.assertAlmostEqual(d["distance_m"], 11990, delta=60)   # the cycle's 11.99 km within 0.5 %
        self.assertFalse(d["fuel_tank_empty"])

    def test_sim_table_and_dt(self):
        r = run("sim", os.path.join(self.DATA, "bev_simple.json"), "--cycle", "JC08", "--dt", "0.02")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("speed error (RMS)", r.stdout)
        self.assertIn("(dt 0.02 s)", r.stdout)

    def test_sim_soc0_and_default(self):
        # the initial SOC: given, or the strategy's default as `cycle` takes it
        bev = os.path.join(self.DATA, "bev_simple.json")
        d = result(run("sim", bev, "--cycle", "JC08", "--soc0", "0.7", "--dt", "0.05", "--json"))
        self.assertLess(d["soc_final"], 0.7)
        fw = result(run("sim", bev, "--cycle", "JC08", "--dt", "0.05", "--json"))
        bw = result(run("cycle", bev, "--cycle", "JC08", "--json"))
        self.assertAlmostEqual(bw["soc_initial"], 1.0, delta=1e-12)  # a BEV starts full (this pack's soc_max)
        self.assertAlmostEqual(fw["soc_final"], bw["soc_final"], delta=0.005)
        r = run("sim", bev, "--cycle", "JC08", "--soc0", "1.5")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--soc0 1.5: expected a number in [0, 1]", r.stderr)

    def test_sim_csv_cycle(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "ramp.csv")
            with open(path, "w") as f:
                f.write("time_s,speed_kmh\n0,0\n10,36\n20,36\n30,0\n")
            r = run("sim", os.path.join(self.DATA, "bev_simple.json"), "--cycle", path, "--json")
            self.assertEqual(r.returncode, 0, r.stderr)
            d = result(r)
            self.assertAlmostEqual(d["distance_m"], 200.0, delta=2.0)  # 50 + 100 + 50 m

    def test_sim_refused(self):
        r = run("sim", os.path.join(self.DATA, "series_simple.json"), "--cycle", "UDDS", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertLess(result(r)["speed_rms_error_kmh"], 1.0)
        r = run("sim", "/nonexistent/v.json", "--cycle", "UDDS")
        self.assertEqual(r.returncode, 1)
        r = run("sim", os.path.join(self.DATA, "p2_simple.json"), "--cycle", "UDDS", "--dt", "0")
        self.assertEqual(r.returncode, 1)
        self.assertIn("parameter dt_s: expected a number in (0, 1], got 0", r.stderr)
        r = run("sim", os.path.join(self.DATA, "p2_simple.json"), "--cycle", "NOPE")
        self.assertEqual(r.returncode, 1)

    def test_sim_usage(self):
        self.assertEqual(run("sim", os.path.join(self.DATA, "p2_simple.json")).returncode, 2)
        self.assertEqual(run("sim").returncode, 2)
ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
P2 = os.path.join(ROOT, "tests", "data", "powertrains", "p2_simple.json")
BEV = os.path.join(ROOT, "tests", "data", "powertrains", "bev_simple.json")


class TestCycleCommand(unittest.TestCase):
    def test_json(self):
        r = run("cycle", P2, "--cycle", "UDDS", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        j = result(r)
        self.assertEqual(j["cycle"], "UDDS")
        for key in ("fuel_kg", "fuel_l_per_100km", "electric_kwh_per_100km", "soc_final", "energy_audit_rel_error"):
            self.assertIsInstance(j[key], (int, float))
        self.assertLess(j["energy_audit_rel_error"], 1e-9)
        self.assertEqual(j["misses"]["count"], 0)
        # one key each (the tool's own parser refuses duplicates)
        json.loads(r.stdout, object_pairs_hook=lambda pairs: self.assertEqual(len(pairs), len(dict(pairs))) or dict(pairs))

    def test_table_csv_and_soc0(self):
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "series.csv")
            r = run("cycle", P2, "--cycle", "HWFET", "--csv", out, "--soc0", "0.55")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(r.stdout.startswith("cycle HWFET: 16.5"))
            self.assertIn("0.5500 ->", r.stdout)
            self.assertIn("audit_rel_error", r.stdout)
            with open(out) as f:
                lines = f.read().splitlines()
            self.assertEqual(len(lines), 766)
            self.assertTrue(lines[0].startswith("time_s,speed_m_s,accel_m_s2,demand_force_n,"))

    def test_cycle_file(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "ramp.csv")
            with open(path, "w") as f:
                f.write("time_s,speed_kmh\n0,0\n10,36\n30,36\n40,0\n")
            j = result(run("cycle", BEV, "--cycle", path, "--json"))
            self.assertEqual(j["cycle"], "ramp")
            self.assertAlmostEqual(j["distance_m"], 300.0, delta=1e-9)
            self.assertEqual(j["fuel_kg"], 0)

    def test_range_and_battery_limit(self):
        # paper 000's EV (2 kWh) on repeated UDDS: the range, and the steps its
        # pack could not supply counted at a glance
        ev = os.path.join(ROOT, "examples", "vehicles", "paper000_ev.json")
        r = run("cycle", ev, "--cycle", "UDDS", "--range", "--soc0", "1")
        self.assertEqual(r.returncode, 0, r.stderr)
        # 2.26 kWh at 12.8 kWh/100 km: about 17.6 km, to the window's bottom
        self.assertRegex(r.stdout, r"range\s+17\.\d+ km \(2 repetitions of the cycle")
        self.assertRegex(r.stdout, r"battery-limited steps\s+\d+  << the battery could not supply these steps "
                                   r"\(\d+ of them empty, the rest at its power limit\)")
        j = result(run("cycle", ev, "--cycle", "UDDS", "--range", "--soc0", "1", "--json"))
        self.assertEqual(j["range_repetitions"], 2)
        self.assertAlmostEqual(j["range_m"] / 1000.0, 17.53, delta=0.05)
        self.assertGreater(j["energy_limited_steps"], 0)
        self.assertGreater(j["battery_limited_steps"], 0)
        self.assertGreaterEqual(j["soc_final"], 0.0)
        self.assertLess(j["energy_audit_rel_error"], 1e-9)
        r = run("cycle", P2, "--cycle", "UDDS", "--range")
        self.assertEqual(r.returncode, 1)
        self.assertIn("pt_backward_range: the range is that of a battery electric vehicle", r.stderr)

    def test_gear_strategy_named(self):
        j = result(run("cycle", "paper000_ice", "--cycle", "UDDS", "--json"))
        self.assertEqual(j["gear_strategy"], "engine_speed_rule")
        self.assertTrue(run("cycle", "paper000_ice", "--cycle", "UDDS").stdout.startswith(
            "cycle UDDS: 11.990 km in 1369 s, gears: engine_speed_rule\n"))

    def test_charge_sustaining(self):
        j = result(run("cycle", P2, "--cycle", "UDDS", "--charge-sustaining", "--json"))
        self.assertGreaterEqual(j["cs_iterations"], 1)
        a = j["energy_audit"]
        self.assertLess(abs(a["battery_chemical_j"]), 0.006 * a["fuel_energy_j"])
        r = run("cycle", BEV, "--cycle", "UDDS", "--charge-sustaining")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stderr, "powertrain: %s: pt_backward_run: charge-sustaining needs a hybrid "
                         "(an engine and a battery)\n" % BEV)

    def test_refused(self):
        r = run("cycle", P2, "--cycle", "WLTC")
        self.assertEqual(r.returncode, 1)
        self.assertIn('no built-in cycle named "WLTC"', r.stderr)
        with tempfile.TemporaryDirectory() as d:
            with open(P2) as f:
                doc = json.load(f)
            doc["control"] = {"strategy": "thermostat"}
            bad = os.path.join(d, "bad.json")
            with open(bad, "w") as f:
                json.dump(doc, f)
            r = run("cycle", bad, "--cycle", "UDDS", "--json")
            self.assertEqual(r.returncode, 1)
            j = error(r)
            self.assertEqual(j["status"], "PT_E_UNSUPPORTED")
            # refused when the file is read, as any other bad key (the file named)
            self.assertEqual(j["message"], bad + ': /control/strategy: "thermostat" is not available for architecture '
                             '"p2" (expected "rule_based" or "cd_cs")')

    def test_usage(self):
        self.assertEqual(run("cycle", P2).returncode, 2)
        self.assertEqual(run("cycle", "--cycle", "UDDS").returncode, 2)
        r = run("cycle", P2, "--cycle", "UDDS", "--soc0", "2")
        self.assertEqual(r.returncode, 2)
        self.assertEqual(r.stderr, "powertrain: --soc0 2: expected a number in [0, 1]\n")
P2 = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "powertrains", "p2_simple.json")


class TestCliDp(unittest.TestCase):
    """powertrain dp: the built-in DP model and ECMS."""

    def test_dp_json(self):
        r = run("dp", P2, "--cycle", "UDDS", "--json", "--soc-points", "61", "--split-points", "11",
                "--soc-min", "0.4", "--soc-max", "0.8", "--soc0", "0.6", "--trajectory")
        self.assertEqual(r.returncode, 0, r.stderr)
        j = result(r)
        self.assertEqual(j["method"], "dp")
        self.assertEqual(j["stages"], 1369)
        self.assertEqual(j["controls"], 55)
        self.assertGreater(j["fuel_kg"], 0.1)
        self.assertAlmostEqual(j["fuel_kg"], j["fuel_g"] / 1000, places=12)
        # the final window: SOC_0 +- 0.001 whatever the grid
        self.assertEqual(j["final_tolerance"], 0.001)
        self.assertLessEqual(abs(j["soc_final"] - 0.6), 0.001 + 1e-12)
        # the SOC-corrected fuel and the final SOC next to the raw fuel
        keys = list(j)
        self.assertEqual(keys[keys.index("fuel_g") + 1:keys.index("fuel_g") + 3], ["fuel_corrected_g", "soc_final"])
        # energy taken from the battery (dE < 0) adds fuel (the hand check is in test_dpmodel.c)
        self.assertLessEqual((j["fuel_corrected_g"] - j["fuel_g"]) * j["battery_stored_change_j"], 0)
        self.assertGreater(j["soc_correction_efficiency"], 0.2)
        self.assertGreater(j["solve_time_s"], 0)
        self.assertEqual(len(j["soc"]), 1370)
        self.assertEqual(len(j["gear"]), 1369)
        self.assertAlmostEqual(sum(j["step_fuel_g"]), j["fuel_g"], places=9)
        self.assertEqual(r.stderr, "")  # no progress when stderr is not a terminal

    def test_threads_identical_and_table(self):
        a = result(run("dp", P2, "--cycle", "HWFET", "--json", "--soc-points", "401", "--threads", "1"))
        b = result(run("dp", P2, "--cycle", "HWFET", "--json", "--soc-points", "401", "--threads", "2"))
        self.assertEqual(a["fuel_g"], b["fuel_g"])
        self.assertEqual(a["soc_final"], b["soc_final"])
        r = run("dp", P2, "--cycle", "HWFET")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertRegex(r.stdout, r"^DP on HWFET .*\n  fuel +\d+\.?\d* g")
        self.assertRegex(r.stdout, r"\n  fuel SOC-corrected +\d+\.?\d* g, \d+\.\d{3} L/100 km \(stored energy [-+]\d")
        # a wider window: the DP ends at its low edge, the correction adds fuel
        w = result(run("dp", P2, "--cycle", "HWFET", "--json", "--final-tolerance", "0.02"))
        self.assertEqual(w["final_tolerance"], 0.02)
        self.assertLess(w["soc_final"], w["soc_initial"] - 0.01)
        self.assertGreater(w["fuel_corrected_g"], w["fuel_g"])

    def test_ecms(self):
        r = run("dp", P2, "--cycle", "UDDS", "--ecms", "--json", "--soc-min", "0.4", "--soc-max", "0.8")
        self.assertEqual(r.returncode, 0, r.stderr)
        j = result(r)
        self.assertEqual(j["method"], "ecms")
        self.assertLessEqual(abs(j["soc_final"] - 0.6), 0.002)
        self.assertGreater(j["equivalence_factor"], 1)
        d = result(run("dp", P2, "--cycle", "UDDS", "--json", "--soc-min", "0.4", "--soc-max", "0.8"))
        self.assertLessEqual(d["fuel_g"], j["fuel_g"])

    def test_ecms_feedback(self):
        args = ("dp", P2, "--cycle", "NEDC", "--ecms", "--soc-points", "201", "--split-points", "41")
        r = run(*args, "--json")  # a constant s: SOC_N(s) jumps across the window
        self.assertEqual(r.returncode, 1)
        self.assertIn("jumps from", r.stderr)
        self.assertIn("PT_DPM_ECMS_FEEDBACK", r.stderr)
        r = run(*args, "--ecms-feedback", "10", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        j = result(r)
        self.assertEqual((j["ecms_feedback"], j["ecms_tolerance"], j["ecms_s_max"]), (10, 0.002, 20))
        self.assertLessEqual(abs(j["soc_final"] - j["soc_initial"]), 0.002)
        t = run(*args, "--ecms-feedback", "10", "--ecms-tolerance", "0.003", "--ecms-s-max", "10")
        self.assertEqual(t.returncode, 0, t.stderr)
        self.assertIn("SOC feedback         kp 10 (tolerance 0.003, s max 10)\n", t.stdout)
        d = result(run("dp", P2, "--cycle", "UDDS", "--json", "--soc-points", "21"))
        self.assertIsNone(d["ecms_feedback"])
        # bad values: not a number or without --ecms is usage (2), out of range is refused (1)
        r = run(*args, "--ecms-feedback", "strong")
        self.assertEqual(r.returncode, 2)
        self.assertIn("powertrain dp: --ecms-feedback: expected a number, got 'strong'\n", r.stderr)
        r = run("dp", P2, "--cycle", "NEDC", "--ecms-feedback", "10")
        self.assertEqual(r.returncode, 2)
        self.assertIn("powertrain dp: --ecms-feedback: only with --ecms\n", r.stderr)
        # and the DP's own options are refused with --ecms, not ignored
        for opt in ("--shift-cost", "--final-min", "--final-max", "--final-tolerance"):
            r = run("dp", P2, "--cycle", "NEDC", "--ecms", opt, "0.5")
            self.assertEqual(r.returncode, 2, opt)
            self.assertIn("powertrain dp: %s: not with --ecms (the DP's only)\n" % opt, r.stderr)
        r = run(*args, "--ecms-feedback", "-1")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stderr, "powertrain: PT_DPM_ECMS_FEEDBACK: expected a number in [0, 1000000], got -1\n")
        r = run(*args, "--ecms-tolerance", "0")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stderr, "powertrain: PT_DPM_ECMS_TOLERANCE: expected a number in (0, 1], got 0\n")

    def test_start_and_shift_prices(self):
        args = ("dp", "paper001_tmed_phev", "--cycle", "UDDS", "--json", "--soc-points", "61", "--split-points", "11")
        priced = result(run(*args))
        free = result(run(*args, "--start-fuel", "0"))
        self.assertEqual(priced["start_fuel_g"], 0.3)
        self.assertEqual((priced["dp_modes"], free["dp_modes"]), (2, 1))
        self.assertLess(priced["engine_starts"], free["engine_starts"])
        shifted = result(run(*args, "--start-fuel", "0", "--shift-cost", "0.5"))
        self.assertEqual(shifted["dp_modes"], 6)
        self.assertLess(shifted["gear_shifts"], free["gear_shifts"])
        r = run(*args[:4], "--shift-cost", "-1")
        self.assertEqual(r.returncode, 1)
        self.assertIn("PT_DPM_SHIFT_COST_G: expected a number in [0, 1000000], got -1", r.stderr)
        t = run(*args[:4])
        self.assertRegex(t.stdout, r"engine starts +\d+ \(0\.3 g each, priced by the DP\), \d+ gear changes")

    def test_infeasible_and_usage(self):
        with tempfile.TemporaryDirectory() as d:
            cyc = os.path.join(d, "short.csv")
            with open(cyc, "w") as f:
                f.write("time_s,speed_kmh\n0,0\n30,40\n60,0\n")
            r = run("dp", P2, "--cycle", cyc, "--soc-min", "0.4", "--soc-max", "0.8", "--soc0", "0.45",
                    "--final-min", "0.79", "--final-max", "0.8")
            self.assertEqual(r.returncode, 1)
            self.assertRegex(r.stderr, r"^powertrain: dpmodel: dp: infeasible: from x_0 = 0.45 the final window "
                                       r"cannot be reached .*; stage 0 \(t = 0 s\), reason 0 \(no model limit there: "
                                       r"the final window is out of reach\)\n$")
            j = error(run("dp", P2, "--cycle", cyc, "--json", "--soc0", "0.45", "--soc-min", "0.4",
                          "--final-min", "0.79", "--final-max", "0.8"))
            self.assertEqual(j["status"], "PT_E_INFEASIBLE")
        self.assertEqual(run("dp", P2).returncode, 2)
        self.assertEqual(run("dp", P2, "--cycle", "UDDS", "--soc-points", "many").returncode, 2)
        self.assertEqual(run("dp", P2, "--cycle", "UDDS", "--frobnicate").returncode, 2)
        r = run("dp", P2, "--cycle", "NOSUCH")
        self.assertEqual(r.returncode, 1)
        r = run("dp", P2, "--cycle", "UDDS", "--soc-points", "1")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(r.stderr, "powertrain: PT_DPM_SOC_POINTS: expected an integer in [2, 100000], got 1\n")



class TestSweep(unittest.TestCase):
    """powertrain sweep STUDY.json: the sizing study (paper 002)."""

    def study(self, d, **extra):
        doc = {"type": "study", "vehicle": os.path.join(ROOT, "examples", "vehicles", "paper002_hetv.json"),
               "cycle": os.path.join(ROOT, "examples", "cycles", "paper002_hetv.csv"),
               "sweep": {"displacement_factors": [1.0, 0.8, 0.3]},
               "dp": {"soc_points": 21, "split_points": 5, "soc_initial": 0.65}}
        doc.update(extra)
        path = os.path.join(d, "study.json")
        with open(path, "w") as f:
            json.dump(doc, f)
        return path

    def test_table_and_json(self):
        with tempfile.TemporaryDirectory() as d:
            path = self.study(d, segments=True,
                              sensitivity={"parameters": ["battery_capacity"], "changes": [-0.1, 0.1]})
            r = run("sweep", path, "--threads", "2")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertRegex(r.stdout, r"^whole cycle:\n +HF +displ\. +engine kW +motor kW +fuel kg +L/100 km +flags\n")
            self.assertIn("terrain 0 segment:", r.stdout)
            self.assertIn("terrain 1 segment:", r.stdout)
            self.assertRegex(r.stdout, r"dp-infeasible[a-z -]* \(stage \d+, reason \d+\)")  # 30 %: flagged, not dropped
            self.assertRegex(r.stdout, r"  optimum: HF 0\.\d{3} \(displacement \d+ %\), \d+\.\d{3} kg")
            self.assertIn("battery capacity", r.stdout)
            j = result(run("sweep", path, "--json"))
            self.assertEqual([s["terrain"] for s in j["sweeps"]], [-1, 0, 1])
            pts = j["sweeps"][0]["points"]
            self.assertEqual(len(pts), 3)
            self.assertEqual(pts[2]["flag_names"][0], "dp_infeasible")
            # the performance of the planetary (hybrid mode) per configuration: the
            # smaller engines lose gradeability at the same total power (eq. 19-20)
            self.assertTrue(j["performance_checked"])
            self.assertGreater(j["base_top_speed_m_s"], 0)
            self.assertGreater(j["base_max_grade"], 0)
            self.assertEqual(pts[0]["top_speed_m_s"], j["base_top_speed_m_s"])
            self.assertLess(pts[1]["max_grade"], pts[0]["max_grade"])
            self.assertIn("gradeability", pts[1]["flag_names"])
            self.assertIsNone(pts[2]["fuel_g"])
            ok = [p["fuel_g"] for p in pts if not p["flags"]]
            self.assertEqual(pts[j["sweeps"][0]["optimum"]]["fuel_g"], min(ok))

    def test_svg_charts(self):
        with tempfile.TemporaryDirectory() as d:
            path = self.study(d, sensitivity={"parameters": ["battery_capacity", "displacement"], "changes": [-0.1, 0.1]})
            hf, sens = os.path.join(d, "hf.svg"), os.path.join(d, "sens.svg")
            r = run("sweep", path, "--svg-hf", hf, "--svg-sensitivity", sens)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(hf) as f:
                text = f.read()
            self.assertTrue(text.startswith("<svg ") and "hybridization factor" in text and "whole cycle" in text)
            with open(sens) as f:
                text = f.read()
            self.assertTrue("battery capacity" in text and "displacement" in text and "<rect" in text)

    def test_refused_and_usage(self):
        with tempfile.TemporaryDirectory() as d:
            path = self.study(d, segment=True)
            r = run("sweep", path)
            self.assertEqual(r.returncode, 1)
            self.assertEqual(r.stderr, "powertrain: %s: /segment: unknown key (did you mean \"segments\"?)\n" % path)
            j = error(run("sweep", path, "--json"))
            self.assertEqual(j["status"], "PT_E_SCHEMA")
        self.assertEqual(run("sweep").returncode, 2)
        self.assertEqual(run("sweep", "a.json", "--threads", "x").returncode, 2)
        self.assertEqual(run("sweep", "a.json", "--frobnicate").returncode, 2)
        self.assertEqual(run("sweep", "/nonexistent/study.json").returncode, 1)


if __name__ == "__main__":
    unittest.main()


class TestSvgCharts(unittest.TestCase):
    """--svg writes a chart a browser can show (no Python involved)."""

    def check_svg(self, args, must_contain):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "chart.svg")
            r = run(*(args + ["--svg", path]))
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(path) as f:
                text = f.read()
            self.assertTrue(text.startswith("<svg "))
            self.assertTrue(text.rstrip().endswith("</svg>"))
            for s in must_contain:
                self.assertIn(s, text)

    def test_perf_traction(self):
        self.check_svg(["perf", "paper000_hev"], ["gear 1", "gear 2", "road load", "polyline"])

    def test_cycle_modes(self):
        self.check_svg(["cycle", "paper001_tmed_phev", "--cycle", "UDDS"], ["motor only", "regenerative braking", "SOC"])

    def test_dp_modes(self):
        self.check_svg(["dp", "paper001_tmed_phev", "--cycle", "UDDS"], ["motor only", "SOC"])

    def test_dp_engine_points(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "engine.svg")
            r = run("dp", "paper001_tmed_phev", "--cycle", "UDDS", "--svg-engine", path)
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(path) as f:
                text = f.read()
            self.assertIn("best-efficiency line", text)
            self.assertIn("<circle", text)
        r = run("dp", "paper000_ev", "--cycle", "UDDS", "--svg-engine", "/tmp/pt-no-engine.svg")
        self.assertNotEqual(r.returncode, 0)

    def legend_and_plot(self, path):
        """(legend texts, plot frame's bottom y) of a chart: the legend is the text
        below the x-axis label, the plot frame the one unfilled rectangle."""
        import xml.etree.ElementTree as ET
        root = ET.parse(path).getroot()  # well-formed XML
        ns = "{http://www.w3.org/2000/svg}"
        frame = [r for r in root.iter(ns + "rect") if r.get("fill") == "none"][0]
        bottom = float(frame.get("y")) + float(frame.get("height"))
        legend = [t.text for t in root.iter(ns + "text") if t.get("y") and float(t.get("y")) > bottom + 45]
        return legend, bottom

    def test_legend_below_the_data_with_the_modes_that_occur(self):
        """Issue 19 item 14: the legend sits below the plot, a BEV's lists no engine mode,
        SOC has its own (right-hand) axis."""
        with tempfile.TemporaryDirectory() as d:
            bev, phev = os.path.join(d, "bev.svg"), os.path.join(d, "phev.svg")
            self.assertEqual(run("cycle", "paper000_ev", "--cycle", "UDDS", "--svg", bev).returncode, 0)
            self.assertEqual(run("cycle", "paper001_tmed_phev", "--cycle", "WLTC_3b", "--soc0", "0.4",
                                 "--svg", phev).returncode, 0)
            legend, _ = self.legend_and_plot(bev)
            self.assertIn("speed (km/h)", legend)
            self.assertIn("SOC (right axis)", legend)
            self.assertIn("motor only", legend)
            for engine_mode in ("engine only", "hybrid", "charging"):
                self.assertNotIn(engine_mode, legend)
            legend, _ = self.legend_and_plot(phev)
            self.assertLessEqual({"engine only", "motor only", "hybrid", "regenerative braking"}, set(legend))
            with open(bev) as f:
                self.assertNotIn("0..1 =", f.read())  # SOC no longer scaled onto the speed axis

    def test_engine_chart_efficiency_contours(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "engine.svg")
            self.assertEqual(run("dp", "paper001_tmed_phev", "--cycle", "UDDS", "--svg-engine", path).returncode, 0)
            with open(path) as f:
                text = f.read()
            labels = __import__("re").findall(r">(\d+) %</text>", text)
            self.assertGreaterEqual(len(labels), 4, labels)  # iso-efficiency lines, labelled in place
            self.assertLessEqual(set(labels), {"20", "25", "28", "31", "34", "37"})
            self.legend_and_plot(path)

    def test_unwritable(self):
        r = run("perf", "paper000_hev", "--svg", "/nonexistent/dir/x.svg")
        self.assertEqual(r.returncode, 1)
        self.assertIn("cannot write the chart", r.stderr)


class TestSpec(unittest.TestCase):
    SPEC = os.path.join(ROOT, "examples", "vehicles", "spec_acura_ilx_2022.json")

    def test_spec_prints_document_and_defaults(self):
        r = run("spec", self.SPEC)
        self.assertEqual(r.returncode, 0, r.stderr)
        doc = json.loads(r.stdout)  # without --json: the document itself
        self.assertEqual(doc["type"], "powertrain")
        self.assertEqual(doc["engine"]["model"], "generic")
        self.assertIn("defaults chosen", r.stderr)
        self.assertTrue(any(n.startswith("wheel radius") for n in doc["defaults_notes"]))
        j = result(run("spec", self.SPEC, "--json"))
        self.assertEqual(j["powertrain"], doc)

    def test_spec_sheet_runs_where_a_vehicle_does(self):
        r = run("cycle", self.SPEC, "--cycle", "HWFET", "--json")
        self.assertEqual(r.returncode, 0, r.stderr)
        j = result(r)
        self.assertLess(abs(j["co2_g_per_km"] * 1.609344 / 177.16 - 1), 0.10)

    def test_spec_bad(self):
        with tempfile.TemporaryDirectory() as d:
            bad = os.path.join(d, "bad.json")
            with open(bad, "w") as f:
                json.dump({"type": "spec_sheet", "test_mass_kg": 1500}, f)
            r = run("spec", bad)
            self.assertEqual(r.returncode, 1)
            self.assertIn("/coast_down: required key is missing", r.stderr)
            self.assertEqual(run("spec").returncode, 2)


class TestEnvelope(unittest.TestCase):
    """Every command's --json has one shape (docs/cli.md) and one vocabulary."""
    P2 = os.path.join(ROOT, "tests", "data", "powertrains", "p2_simple.json")

    def test_every_command(self):
        study = os.path.join(ROOT, "examples", "studies", "paper002_hf.json")
        runs = {
            "version": ("--version",), "list": ("list", "cycle"), "check": ("check", "UDDS"),
            "show": ("show", "paper000_ev"), "perf": ("perf", "paper000_ev"),
            "sim": ("sim", "paper000_ev", "--cycle", "UDDS", "--dt", "0.1"),
            "cycle": ("cycle", "paper000_ev", "--cycle", "UDDS"),
            "dp": ("dp", self.P2, "--cycle", "UDDS", "--soc-points", "21", "--split-points", "5"),
            "spec": ("spec", os.path.join(VEHICLES, "spec_acura_ilx_2022.json")),
        }
        for command, args in runs.items():
            r = run(*args, "--json")
            self.assertEqual(r.returncode, 0, (command, r.stderr))
            j = envelope(r)
            self.assertEqual((j["command"], j["ok"]), (command, True))
        self.assertEqual(envelope(run("--json"))["command"], "demo")
        del study

    def test_one_vocabulary(self):
        """The same figure has the same key and unit in sim, cycle and dp."""
        common = {"distance_m", "fuel_g", "fuel_kg", "fuel_l_per_100km", "soc_initial", "soc_final"}
        sim = result(run("sim", self.P2, "--cycle", "UDDS", "--dt", "0.05", "--json"))
        bw = result(run("cycle", self.P2, "--cycle", "UDDS", "--json"))
        dp = result(run("dp", self.P2, "--cycle", "UDDS", "--soc-points", "41", "--json"))
        for r in (sim, bw, dp):
            self.assertLessEqual(common, set(r))
            # L/100 km = g / density / (km / 100): the same conversion everywhere
            self.assertAlmostEqual(r["fuel_l_per_100km"] / (r["fuel_g"] / (r["distance_m"] / 1e5)),
                                   bw["fuel_l_per_100km"] / (bw["fuel_g"] / (bw["distance_m"] / 1e5)), delta=1e-12)
        self.assertAlmostEqual(sim["fuel_kg"] * 1000, sim["fuel_g"], delta=1e-9)
        # forward and backward drive the same car on the same cycle: within 5 % on fuel
        self.assertLess(abs(sim["fuel_l_per_100km"] / bw["fuel_l_per_100km"] - 1), 0.05)

    def test_input_echoed_and_failure_shape(self):
        j = envelope(run("cycle", "paper000_ice", "--cycle", "UDDS", "--soc0", "0.5", "--json"))
        self.assertEqual(j["input"], {"vehicle": "paper000_ice", "cycle": "UDDS", "soc0": 0.5,
                                      "charge_sustaining": False, "range": False})
        r = run("cycle", "nowhere.json", "--cycle", "UDDS", "--json")
        self.assertEqual(r.returncode, 1)
        e = error(r)
        self.assertEqual(e["status"], "PT_E_IO")
        self.assertEqual(e["message"], "nowhere.json: cannot open: No such file or directory")

    def test_warnings_of_loaded_documents(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(VEHICLES, "paper000_ice.json")) as f:
                doc = json.load(f)
            doc["vehicle"]["mass_kg"] = 1.2  # t given as kg: legal, warned
            path = os.path.join(d, "light.json")
            with open(path, "w") as f:
                json.dump(doc, f)
            r = run("perf", path, "--json")
            self.assertEqual(r.returncode, 0, r.stderr)
            w = envelope(r)["warnings"]
            self.assertEqual([(x["source"], x["pointer"]) for x in w], [(path, "/vehicle/mass_kg")])
            self.assertEqual(r.stderr, "")  # with --json, in the envelope only
            r = run("perf", path)
            self.assertIn("powertrain: warning: %s: /vehicle/mass_kg: 1.2 kg" % path, r.stderr)


class TestProgress(unittest.TestCase):
    """A long run shows a progress bar with an estimate on a terminal, and
    nothing when stderr is not one or with --json (issue 19 item 8)."""

    @unittest.skipUnless(__import__("shutil").which("script"), "needs util-linux's script for a terminal")
    def test_bar_on_a_terminal_only(self):
        P2 = os.path.join(ROOT, "tests", "data", "powertrains", "p2_simple.json")
        cmd = "%s dp %s --cycle UDDS --soc-points 101" % (CLI, P2)
        tty = subprocess.run(["script", "-qec", cmd, "/dev/null"], capture_output=True, text=True)
        self.assertEqual(tty.returncode, 0, tty.stdout)
        frames = tty.stdout.replace("\r", "\n")
        self.assertIn("dp: backward pass [####################] 100 %", frames)
        self.assertRegex(frames, r"dp: backward pass \[#* *\] +\d+ % +\d+\.\d s left")
        piped = run("dp", P2, "--cycle", "UDDS", "--soc-points", "101")
        self.assertNotIn("backward pass", piped.stderr)
        js = subprocess.run(["script", "-qec", cmd + " --json", "/dev/null"], capture_output=True, text=True)
        self.assertNotIn("backward pass", js.stdout)
        with tempfile.TemporaryDirectory() as d:  # the sweep counts its configurations
            study = os.path.join(d, "s.json")
            with open(study, "w") as f:
                json.dump({"type": "study", "vehicle": os.path.join(VEHICLES, "paper002_hetv.json"),
                           "cycle": os.path.join(ROOT, "examples", "cycles", "paper002_hetv.csv"),
                           "sweep": {"displacement_factors": [1.0, 0.9]}, "dp": {"soc_points": 21, "split_points": 5}}, f)
            tty = subprocess.run(["script", "-qec", "%s sweep %s" % (CLI, study), "/dev/null"], capture_output=True,
                                 text=True)
            self.assertEqual(tty.returncode, 0, tty.stdout)
            self.assertIn("sweep: configurations [####################] 100 %", tty.stdout.replace("\r", "\n"))


class TestDemoNamesEveryCommand(unittest.TestCase):
    def test_more_line(self):
        r = run()
        self.assertEqual(r.returncode, 0, r.stderr)
        more = [l for l in r.stdout.splitlines() if l.startswith("More: powertrain ")][0]
        listed = set(more[len("More: powertrain "):].split(" | "))
        helped = set(__import__("re").findall(r"^  ([a-z]+) ", run("help").stdout, __import__("re").M)) - {"help"}
        self.assertEqual(helped - listed, set())  # every command of the help is named
        for cmd in listed:
            self.assertEqual(run(cmd, "--help").returncode, 0, cmd)


class TestCheckInline(unittest.TestCase):
    def test_inline_and_builtin_patch(self):
        r = run("check", '{"builtin": "paper000_hev", "vehicle": {"mass_kg": 1600}}', "UDDS")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("1600 kg", r.stdout)
        r = run("check", '{"type": "vehicle", "mass_kg": -1}')
        self.assertEqual(r.returncode, 1)
        self.assertIn("/mass_kg", r.stderr)


class TestListAndSimFiles(unittest.TestCase):
    def test_list_by_kind(self):
        r = run("list", "engine")
        self.assertEqual(r.returncode, 0)
        rows = [l.split()[0] for l in r.stdout.splitlines()[1:] if l and not l.startswith(" ") and "built-in" not in l]
        self.assertTrue(rows and all(k == "engine" for k in rows), rows)
        j = result(run("list", "engine", "--json"))
        self.assertEqual({e["kind"] for e in j["builtins"]}, {"engine"})
        everything = result(run("list", "--json"))["builtins"]
        self.assertEqual(len(j["builtins"]), sum(1 for e in everything if e["kind"] == "engine"))
        self.assertFalse(any(e["summary"].endswith("...") for e in everything))  # summaries in full
        r = run("list", "steam")
        self.assertEqual(r.returncode, 2)
        self.assertIn("no built-in entries of kind 'steam'", r.stderr)

    def test_sim_csv_and_svg(self):
        with tempfile.TemporaryDirectory() as d:
            csv, svg = os.path.join(d, "s.csv"), os.path.join(d, "s.svg")
            r = run("sim", "paper000_hev", "--cycle", "UDDS", "--dt", "0.05", "--csv", csv, "--svg", svg, "--json")
            self.assertEqual(r.returncode, 0, r.stderr)
            res = result(r)
            with open(csv) as f:
                rows = [l.split(",") for l in f.read().splitlines()]
            head = rows[0]
            self.assertEqual(head[:3], ["time_s", "speed_m_s", "accel_m_s2"])
            t = [float(x[head.index("time_s")]) for x in rows[1:]]
            self.assertAlmostEqual(t[1] - t[0], 0.1, delta=1e-9)       # a row every 0.1 s
            self.assertAlmostEqual(t[-1], res["duration_s"], delta=0.1)
            last = rows[-1]
            self.assertAlmostEqual(float(last[head.index("distance_m")]), res["distance_m"], delta=1e-6 * res["distance_m"])
            self.assertAlmostEqual(float(last[head.index("fuel_used_g")]), res["fuel_g"], delta=1e-6 * res["fuel_g"])
            self.assertAlmostEqual(float(last[head.index("soc")]), res["soc_final"], delta=1e-9)
            with open(svg) as f:
                self.assertTrue(f.read().startswith("<svg"))


class TestCliDocs(unittest.TestCase):
    """docs/cli.md documents every command, every option in the usage texts,
    and every key the commands print (docs/json.md holds the library's
    reports: the performance report, the study report, the control)."""
    DOCS = os.path.join(ROOT, "docs")

    def text(self, name):
        with open(os.path.join(self.DOCS, name), encoding="utf-8") as f:
            return f.read()

    def keys(self, obj, out):
        if isinstance(obj, dict):
            for k, v in obj.items():
                out.add(k)
                self.keys(v, out)
        elif isinstance(obj, list):
            for v in obj:
                self.keys(v, out)
        return out

    def test_every_key_documented(self):
        documented = self.text("cli.md") + self.text("json.md")
        P2 = os.path.join(ROOT, "tests", "data", "powertrains", "p2_simple.json")
        runs = [("list", "cycle"), ("check", "UDDS"), ("perf", "paper000_hev"),
                ("sim", P2, "--cycle", "UDDS", "--dt", "0.1"), ("cycle", P2, "--cycle", "UDDS"),
                ("cycle", "paper000_ev", "--cycle", "UDDS", "--range"),
                ("dp", P2, "--cycle", "UDDS", "--soc-points", "21", "--trajectory"),
                ("dp", P2, "--cycle", "UDDS", "--soc-points", "21", "--ecms"), ("--version",), ()]
        missing = set()
        for args in runs:
            j = envelope(run(*args, "--json"))
            for k in self.keys(j, set()):
                if "`%s`" % k not in documented and not k.startswith("--"):
                    missing.add((args[0] if args else "demo", k))
        self.assertEqual(sorted(missing), [])

    def test_every_command_and_option_documented(self):
        cli = self.text("cli.md")
        for cmd in ("list", "check", "show", "perf", "sim", "cycle", "dp", "sweep", "spec"):
            r = run(cmd, "--help")
            self.assertIn("### `%s" % cmd, cli)
            for opt in set(__import__("re").findall(r"--[a-z][a-z0-9-]*", r.stdout)) - {"--json", "--help"}:
                self.assertIn("`%s" % opt, cli, (cmd, opt))
