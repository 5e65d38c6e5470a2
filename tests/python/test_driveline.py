"""The Python binding of the driveline components: gearbox, clutch, torque
coupler and planetary gear set (hand values from papers 000 and 002)."""
import json
import math
import unittest

import powertrain


class TestGearbox(unittest.TestCase):
    def test_paper000_motor_speed_at_100_kmh(self):
        with powertrain.Gearbox.builtin("gearbox_2speed_paper000") as g:
            self.assertEqual(g.gear_count, 2)
            w_wheel = 100 / 3.6 / 0.32
            w1, _ = g.input(1, w_wheel, 0.0)
            w2, _ = g.input(2, w_wheel, 0.0)
            self.assertAlmostEqual(w1, 1245.6597222, places=6)  # 14.35 * 86.8056
            self.assertAlmostEqual(w2, 640.625, places=9)        # 7.38 * 86.8056

    def test_paper002_efficiency_both_directions(self):
        g = powertrain.Gearbox.builtin("gearbox_5speed_paper002")
        for gear, r in enumerate([4.428, 2.087, 1.406, 0.944, 0.647], start=1):
            self.assertEqual(g.ratio(gear), r)
            w_in, t_in = g.input(gear, 100.0, 1000.0)
            self.assertAlmostEqual(w_in * t_in * 0.95 / 1e5, 1.0, places=12)
            w_in, t_in = g.input(gear, 100.0, -1000.0)
            self.assertAlmostEqual(w_in * t_in / (0.95 * -1e5), 1.0, places=12)
        g.close()

    def test_arrays_and_round_trip(self):
        g = powertrain.Gearbox.from_json({"ratios": [3, 2, 1], "final_drive_ratio": 3.5, "efficiency": 0.9})
        w_in, t_in = g.input([1, 2, 3], [10.0, 20.0, 30.0], 100.0)
        w_out, t_out = g.output([1, 2, 3], w_in, t_in)
        for a, b in zip(list(w_out), [10.0, 20.0, 30.0]):
            self.assertAlmostEqual(a, b, places=12)
        for a in list(t_out):
            self.assertAlmostEqual(a, 100.0, places=10)
        text = g.to_json()
        self.assertEqual(powertrain.Gearbox.from_json(text).to_json(), text)

    def test_shift_map_and_errors(self):
        g = powertrain.Gearbox.from_json({
            "ratios": [3, 2], "shift_map": {"speed": "output", "load": [0, 1],
                                             "upshift_rad_s": [[20, 40]], "downshift_rad_s": [[15, 25]]}})
        self.assertEqual(g.shift(1, 21.0, 0.0), 2)
        self.assertEqual(g.shift(2, 16.0, 0.0), 2)
        self.assertEqual(g.shift(2, 14.0, 0.0), 1)
        with self.assertRaises(powertrain.RangeError) as cm:
            g.ratio(3)
        self.assertEqual(cm.exception.message, "gearbox: gear 3 does not exist (gears 1 to 2)")
        with self.assertRaises(powertrain.UnsupportedError):
            powertrain.Gearbox.from_json('{"ratios": [2, 1]}').shift(1, 10.0, 0.5)
        with self.assertRaises(powertrain.RangeError) as cm:
            powertrain.Gearbox.from_json('{"ratios": [2, 3]}')
        self.assertEqual(cm.exception.message,
                         "/ratios/1: expected a number < 2 (ratios from 1st gear must be strictly decreasing), got 3")


class TestClutch(unittest.TestCase):
    def test_states(self):
        c = powertrain.Clutch.from_json({"type": "clutch", "torque_capacity_nm": 300, "efficiency": 0.98})
        self.assertEqual(c.capacity, 300.0)
        self.assertEqual(c.torque("open", 1.0, 100.0, 200.0, 50.0), (0.0, 0.0, "open"))
        t, to, st = c.torque("locked", 1.0, 200.0, 100.0, 100.0)
        self.assertEqual((t, st), (200.0, "locked"))
        self.assertAlmostEqual(to, 196.0, places=12)
        t, _, st = c.torque("locked", 1.0, 400.0, 100.0, 100.0)
        self.assertEqual((t, st), (300.0, "slipping"))
        t, _, st = c.torque("slipping", 0.5, 0.0, 80.0, 100.0)
        self.assertEqual((t, st), (-150.0, "slipping"))
        self.assertAlmostEqual(c.slip_loss(t, 80.0 - 100.0), 3000.0, places=9)
        with self.assertRaises(powertrain.RangeError):
            c.torque("locked", 1.2, 0.0, 0.0, 0.0)
        self.assertEqual(powertrain.Clutch.from_json(c.to_json()).to_json(), c.to_json())


class TestCoupler(unittest.TestCase):
    def test_paper000_relations(self):
        c = powertrain.Coupler.from_json({"type": "torque_coupler", "ratio_1": 2, "ratio_2": 3,
                                          "efficiency_1": 0.9, "efficiency_2": 0.9})
        w1, w2 = c.input_speeds(100.0)
        self.assertEqual((w1, w2), (200.0, 300.0))
        t3, w3 = c.output(50.0, w1, 20.0, w2)
        self.assertAlmostEqual(t3 * w3 / (0.9 * (50.0 * w1 + 20.0 * w2)), 1.0, places=12)
        t1, t2 = c.split(t3, w3, 60.0 * 0.9 / t3)
        self.assertAlmostEqual(t1, 50.0, places=10)
        self.assertAlmostEqual(t2, 20.0, places=10)
        self.assertAlmostEqual(c.split_t2(t3, w3, 20.0), 50.0, places=10)
        t1s, t2s = c.split(t3, w3, [0.0, 0.5, 1.0])
        self.assertEqual(len(list(t1s)), 3)
        with self.assertRaises(powertrain.InfeasibleError):
            c.output(50.0, 200.0, 20.0, 299.0)


class TestPlanetary(unittest.TestCase):
    def test_paper002(self):
        p = powertrain.Planetary.builtin("planetary_paper002")
        self.assertEqual(p.roles, {"engine": "carrier", "motor": "sun", "output": "ring"})
        self.assertAlmostEqual(p.speed("sun", carrier=100.0, ring=50.0), 227.3, places=10)
        tq = p.torques("ring", 254.6)
        self.assertAlmostEqual(tq["sun"], 100.0, places=10)
        self.assertAlmostEqual(tq["carrier"], -354.6, places=10)
        we, te, tm = p.engine_point(50.0, 1000.0, 227.3)
        self.assertAlmostEqual(we, 100.0, places=10)
        self.assertAlmostEqual((te * we + tm * 227.3) / 5e4, 1.0, places=12)
        doc = json.loads(p.to_json())
        self.assertEqual(doc["ring_to_sun_ratio"], 2.546)

    def test_limits_and_grid(self):
        p = powertrain.Planetary.from_json({"ring_to_sun_ratio": 2.546, "engine": "carrier", "motor": "sun",
                                            "output": "ring", "speed_limit_rad_s": {"carrier": 300}})
        grid = [-600 + 1200 * i / 260 for i in range(261)]
        we, te, tm, ok = p.engine_point(400.0, 800.0, grid)
        self.assertEqual(sum(ok), 140)
        self.assertTrue(all(abs(w) <= 300 for w, f in zip(list(we), ok) if f))
        with self.assertRaises(powertrain.RangeError) as cm:
            p.check_speeds(0.0, 301.0, 0.0)
        self.assertEqual(cm.exception.message, "planetary: carrier (engine) speed 301 rad/s exceeds its limit of 300 rad/s")
        with self.assertRaises(powertrain.RangeError):
            p.engine_point(float("nan"), 800.0, grid)
        self.assertTrue(math.isfinite(p.speed("ring", sun=1.0, carrier=2.0)))


if __name__ == "__main__":
    unittest.main()
