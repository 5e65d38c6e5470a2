"""powertrain.Powertrain and its performance analyses (paper 000): hand
checks on paper 000's Table 1 vehicle, closed forms, curves, errors."""
import json
import math
import os
import unittest

import powertrain

HERE = os.path.dirname(os.path.abspath(__file__))
VEHICLES = os.path.join(HERE, "..", "..", "examples", "vehicles")


def bev(**motor):
    m = {"rated_power_w": 200000, "peak_power_w": 200000, "base_speed_rad_s": 1000, "max_speed_rad_s": 1100,
         "efficiency": 0.9}
    m.update(motor)
    return {"type": "powertrain", "architecture": "bev",
            "vehicle": {"mass_kg": 1500, "wheel_radius_m": 0.3, "rotating_mass_factor": 1.0,
                        "drag_coefficient": 0.0, "frontal_area_m2": 2.0, "air_density_kg_m3": 1.2,
                        "rolling_resistance_coefficient": 0.0, "adhesion_coefficient": 2.0},
            "motor": m, "battery": {"builtin": "battery_li7_saft", "modules_in_series": 30},
            "gearbox": {"ratios": [1.0], "final_drive_ratio": 5.0, "efficiency": 1.0}}


class TestPowertrain(unittest.TestCase):
    def setUp(self):
        self.ev = powertrain.Powertrain.from_file(os.path.join(VEHICLES, "paper000_ev.json"))
        self.hev = powertrain.Powertrain.from_file(os.path.join(VEHICLES, "paper000_hev.json"))

    def tearDown(self):
        self.ev.close()
        self.hev.close()

    def test_info_and_point(self):
        self.assertEqual(self.ev.info(), {"architecture": "bev", "gears": 2, "modes": ["electric"]})
        self.assertEqual(self.hev.info()["modes"], ["electric", "engine", "hybrid"])
        op = self.ev.operating_point(20.0, 0.0, 0.0, 2)
        self.assertAlmostEqual(op["wheel_speed"], 20.0 / 0.32, delta=1e-12)
        self.assertAlmostEqual(op["motor_speed"], 20.0 / 0.32 * 4.1 * 1.8, delta=1e-9)
        self.assertEqual(op["infeasible"], 0)
        f, lim = self.ev.max_tractive_force("electric", 1, 5.0)
        # constant torque below the base speed: 120 kW / 314.16 rad/s x 14.35 x 0.92 / 0.32
        self.assertAlmostEqual(f, 120000 / (100 * math.pi) * 4.1 * 3.5 * 0.92 / 0.32, delta=1e-6)

    def test_top_speed_is_8000_rpm_in_second(self):
        t = self.ev.top_speed("electric")
        self.assertAlmostEqual(t["speed_kmh"], 8000 * math.pi / 30 * 0.32 / (4.1 * 1.8) * 3.6, delta=1e-9)
        self.assertEqual((t["gear"], t["limit"]), (2, "motor_speed"))

    def test_grade_adhesion_and_unbounded(self):
        g = self.ev.max_grade("electric")
        self.assertAlmostEqual(g["grade_pct"], 46.5, delta=1e-9)  # 0.8 x 0.6 - 0.015
        self.assertEqual(g["limit"], "adhesion")
        g = self.ev.max_grade("electric", ignore_adhesion=True)
        self.assertIsNone(g["grade"])  # D >= sqrt(1 + f^2): any grade
        self.assertEqual(g["limit"], "none")
        self.assertAlmostEqual(g["angle_deg"], 90.0, delta=1e-12)

    def test_constant_force_accel(self):
        with powertrain.Powertrain.from_json(bev()) as p:
            F = 200.0 * 5 / 0.3
            a = p.accel_time("electric", 0, 100)
            self.assertAlmostEqual(a["time_s"], 1500 * (100 / 3.6) / F, delta=1e-9)
            self.assertEqual(a["shift_speeds_m_s"], [])

    def test_curves(self):
        v, f = self.ev.curve("electric", "tractive_force", gear=1, points=50)
        self.assertEqual(len(v), 50)
        self.assertTrue(all(f[k] >= f[k + 1] - 1e-9 for k in range(49)))
        v, r = self.ev.curve("electric", "road_load", points=50)
        self.assertTrue(all(r[k] < r[k + 1] for k in range(49)))
        with self.assertRaises(ValueError):
            self.ev.curve("electric", "torque")

    def test_report_and_matching(self):
        rep = self.hev.performance()
        self.assertEqual([m["mode"] for m in rep["modes"]], ["electric", "engine", "hybrid"])
        for m in rep["modes"]:
            for key in ("top_speed_kmh", "max_grade_pct", "accel_0_100_s", "top_speed_limit"):
                self.assertIn(key, m)
        hyb = rep["modes"][2]
        self.assertLess(hyb["accel_0_100_s"], rep["modes"][0]["accel_0_100_s"])
        m = self.ev.match()
        self.assertAlmostEqual(m["i1"], 3.5)
        self.assertGreater(m["i1"], m["i1_max"])  # Table 1's first gear slips
        n, text = self.ev.check_targets()
        self.assertEqual(n, rep["failures"])
        self.assertEqual(n, 0)  # the simulated figures meet the targets: the verdict
        self.assertIn("hint estimate, i1 <= adhesion bound", text)  # paper 000's estimate, a hint
        self.assertEqual(rep["estimate_failures"], 2)

    def test_errors(self):
        with powertrain.Powertrain.from_file(os.path.join(VEHICLES, "paper000_ice.json")) as ice:
            with self.assertRaises(powertrain.PowertrainError) as cm:
                ice.top_speed("electric")
            self.assertIn("this powertrain has no electric mode", str(cm.exception))
        d = bev()
        d["targets"] = {"top_speed_kmh": -1}
        with self.assertRaises(powertrain.PowertrainError) as cm:
            powertrain.Powertrain.from_json(d).match()
        self.assertIn("/targets/top_speed_kmh: expected a number in (0, 1000], got -1", str(cm.exception))
        with self.assertRaises(ValueError):
            self.ev.top_speed("steam")


if __name__ == "__main__":
    unittest.main()


class TestPlanetary(unittest.TestCase):
    """Paper 002's tracked hybrid (speed coupling): electric and hybrid modes."""

    def setUp(self):
        self.p = powertrain.Powertrain.from_file(os.path.join(VEHICLES, "paper002_hetv.json"))

    def tearDown(self):
        self.p.close()

    def test_modes_and_electric_force(self):
        self.assertEqual(self.p.info(), {"architecture": "planetary", "gears": 5,
                                         "modes": ["electric", "hybrid"]})  # no engine-only mode
        motor = self.p.components()["motor"]
        # carrier locked: w_m = -k rm ro w (eq. 18), ring torque k rm T_m per side (eq. 19)
        k, rm, ro, r, v = 2.546, 8.0, 4.0, 0.26, 1.0
        wm = k * rm * ro * v / r
        f, lim = self.p.max_tractive_force("electric", 1, v)
        self.assertEqual(lim, "full_load")
        self.assertAlmostEqual(f, 2 * ro * k * rm * motor.max_torque(wm) / r, delta=1e-9 * f)
        # the operating point at that force is feasible with the carrier locked (u = -2),
        # 3 % more is not: the demand set through the acceleration, F = F_road + m_eq a
        road = self.p.operating_point(v, 0.0, 0.0, 1, -2.0)["wheel_torque"] / r
        meq = self.p.equivalent_mass("electric", 1)
        ok = self.p.operating_point(v, (f * (1 - 1e-9) - road) / meq, 0.0, 1, -2.0)
        self.assertEqual(ok["infeasible"], 0)
        self.assertAlmostEqual(ok["wheel_torque"], f * r, delta=1e-6 * f)
        more = self.p.operating_point(v, (1.03 * f - road) / meq, 0.0, 1, -2.0)
        self.assertNotEqual(more["infeasible"], 0)

    def test_hybrid_performance(self):
        top = self.p.top_speed("hybrid")
        self.assertEqual(top["limit"], "power")
        self.assertGreater(top["speed_kmh"], 50)
        with self.assertRaises(powertrain.UnsupportedError):
            self.p.top_speed("engine")


class TestComponents(unittest.TestCase):
    def test_borrowed_components(self):
        p = powertrain.Powertrain.builtin("paper001_tmed_phev")
        c = p.components()
        self.assertGreater(c["engine"].rated_power()[0], 60e3)
        self.assertEqual(c["gearbox"].gear_count, 6)
        c["engine"].close()  # a view: closing it does not free the powertrain's engine
        self.assertGreater(p.components()["engine"].rated_power()[0], 60e3)
        bev = powertrain.Powertrain.builtin("paper000_ev")
        self.assertIsNone(bev.components()["engine"])
