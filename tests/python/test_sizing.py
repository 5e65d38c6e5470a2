"""powertrain.sizing: dicts from the sizing study, and the "dp" task kind of powertrain.sweep."""
import json
import os
import unittest

import powertrain
import powertrain.sizing as sizing
import powertrain.sweep as sweep

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
HETV = os.path.join(ROOT, "examples", "vehicles", "paper002_hetv.json")
CSV = os.path.join(ROOT, "examples", "cycles", "paper002_hetv.csv")
FAST = dict(soc_points=21, split_points=5, soc_initial=0.65)


class TestSizing(unittest.TestCase):
    def test_configuration(self):
        base = sizing.configuration(HETV, CSV, 1.0)
        c = sizing.configuration(HETV, CSV, 0.8)
        total = base["engine_power_w"] + base["motor_power_w"]
        self.assertAlmostEqual(c["engine_power_w"] + c["motor_power_w"], total, delta=1e-9 * total)
        self.assertAlmostEqual(c["hf"], c["motor_power_w"] / total, places=12)
        self.assertAlmostEqual(c["engine_power_w"] / base["engine_power_w"], 0.8 ** (2 / 3), places=9)
        self.assertIsNone(c["fuel_g"])  # no DP run: nothing reported as fuel
        with self.assertRaises(powertrain.PowertrainError):
            sizing.configuration(HETV, CSV, 0.0)

    def test_sweep_and_tasks(self):
        r = sizing.sweep(HETV, CSV, [1.0, 0.8], terrain=1, **FAST)
        self.assertEqual(len(r["points"]), 2)
        feasible = [p for p in r["points"] if not p["flags"]]
        self.assertTrue(feasible)
        self.assertEqual(r["points"][r["optimum"]]["fuel_g"], min(p["fuel_g"] for p in feasible))
        self.assertEqual(sum(r["points"][0]["mode_steps"].values()), r["points"][1]["mode_steps"]["standstill"]
                         + sum(v for k, v in r["points"][1]["mode_steps"].items() if k != "standstill"))
        # the same points through powertrain.sweep.run (sequential executor here; any executor in use)
        tasks = [sizing.dp_task(HETV, CSV, d, terrain=1, **FAST) for d in (1.0, 0.8)]
        pts = sweep.run(tasks, executor=sweep.sequential())
        pool = sweep.run(tasks, max_workers=2)  # worker processes, as a Dask cluster would run them
        for a, b in zip(pool, pts):
            self.assertEqual(a["fuel_g"], b["fuel_g"])
        for a, b in zip(pts, r["points"]):
            a, b = dict(a), dict(b)
            a.pop("dp_time_s")
            b.pop("dp_time_s")
            self.assertEqual(a, b)

    def test_study_document(self):
        doc = {"type": "study", "vehicle": HETV, "cycle": CSV, "sweep": {"displacement_factors": [1.0, 0.9]},
               "segments": True, "sensitivity": {"parameters": ["battery_capacity"], "changes": [-0.1, 0.1]},
               "dp": {"soc_points": 21, "split_points": 5, "soc_initial": 0.65}}
        seen = []
        r = sizing.study(json.dumps(doc), threads=2, progress=lambda done, total: seen.append((done, total)))
        # 2 factors x (whole cycle, 2 terrains, the whole cycle again) + 1 parameter x (reference + 2 changes)
        self.assertEqual(seen[-1], (11, 11))
        self.assertEqual([d for d, _ in seen], sorted(d for d, _ in seen))
        self.assertEqual(r["type"], "study_report")
        self.assertEqual([s["terrain"] for s in r["sweeps"]], [-1, 0, 1])
        self.assertIn("battery_capacity", r["sensitivity"]["parameters"])
        with self.assertRaises(powertrain.CancelledError):
            sizing.study(json.dumps(doc), progress=lambda done, total: done >= 1)

        class Stop(Exception):
            pass

        def stop(done, total):
            raise Stop("from the callback")
        with self.assertRaises(Stop):  # the callback's own exception, not "cancelled"
            sizing.study(json.dumps(doc), progress=stop)
        with self.assertRaises(powertrain.PowertrainError) as e:
            sizing.study(json.dumps({"type": "study", "cycle": "UDDS"}))
        self.assertIn("/vehicle: required key missing", str(e.exception))


if __name__ == "__main__":
    unittest.main()
