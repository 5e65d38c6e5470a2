"""powertrain.Vehicle: forces against hand calculations, arrays against
points, track forces, errors, JSON round trip."""
import math
import os
import unittest

import powertrain

HERE = os.path.dirname(os.path.abspath(__file__))
DOCS = os.path.join(HERE, "..", "data", "vehicles")
G0 = 9.80665


class TestWheeled(unittest.TestCase):
    def setUp(self):
        self.v = powertrain.Vehicle.from_file(os.path.join(DOCS, "paper000_body.json"))

    def tearDown(self):
        self.v.close()

    def test_forces_at_100_kmh(self):
        f = self.v.forces(100 / 3.6)
        self.assertAlmostEqual(f["roll"], 1500 * G0 * 0.015, places=9)           # 220.65 N
        self.assertAlmostEqual(f["aero"], 0.5 * 1.2041 * 0.3 * 2.2 * (100 / 3.6) ** 2, places=9)  # 306.60 N
        self.assertEqual(f["grade"], 0.0)
        force, power = self.v.tractive_force(100 / 3.6)
        self.assertAlmostEqual(force, f["roll"] + f["aero"], places=9)
        self.assertAlmostEqual(power, force * 100 / 3.6, places=6)

    def test_grade_is_exact(self):
        f = self.v.forces(10.0, 0.0, 0.1)
        self.assertAlmostEqual(f["grade"], 1500 * G0 * 0.1 / math.sqrt(1.01), places=9)
        self.assertAlmostEqual(f["roll"], 1500 * G0 * 0.015 / math.sqrt(1.01), places=9)

    def test_arrays_match_points(self):
        speeds, accels = [0.0, 5.0, 20.0, 35.0], [1.0, 0.5, 0.0, -0.5]
        forces, powers = self.v.tractive_force(speeds, accels, 0.02)
        for k, s in enumerate(speeds):
            f, p = self.v.tractive_force(s, accels[k], 0.02)
            self.assertEqual(forces[k], f)
            self.assertEqual(powers[k], p)
        d = self.v.dynamic_factor(speeds, forces)
        for k, s in enumerate(speeds):
            c = 1 / math.sqrt(1 + 0.02 ** 2)
            self.assertAlmostEqual(d[k], 0.015 * c + 0.02 * c + accels[k] / G0, places=12)

    def test_adhesion_and_params(self):
        self.assertAlmostEqual(self.v.max_tractive_force(10.0), 0.8 * 1500 * G0, places=9)
        self.assertEqual(self.v.body, "wheeled")
        self.assertEqual(self.v.param("mass_kg"), 1500.0)
        self.assertAlmostEqual(self.v.equivalent_mass(1.024), 1500 + 1.024 / 0.32 ** 2, places=9)

    def test_round_trip(self):
        text = self.v.to_json()
        with powertrain.Vehicle.from_json(text) as w:
            self.assertEqual(w.to_json(), text)
            self.assertEqual(w.tractive_force(12.0, 0.3, 0.05), self.v.tractive_force(12.0, 0.3, 0.05))

    def test_errors(self):
        with self.assertRaises(powertrain.RangeError) as cm:
            self.v.tractive_force(-1.0)
        self.assertEqual(cm.exception.message, "vehicle: speed = -1 m/s (expected a finite number >= 0)")
        with self.assertRaises(powertrain.SchemaError) as cm:
            powertrain.Vehicle.from_json({"type": "vehicle", "mass_kg": 1500, "wheel_radius_m": 0.3,
                                          "drag_coefficient": 0.3, "frontal_area_m2": 2.2,
                                          "rolling_resistance_coefficient": 0.01,
                                          "coast_down": {"a_n": 1, "c_n_s2_m2": 0.4}})
        self.assertIn("not both", cm.exception.message)


class TestTracked(unittest.TestCase):
    def setUp(self):
        self.v = powertrain.Vehicle.from_file(os.path.join(DOCS, "paper002_hetv.json"))

    def tearDown(self):
        self.v.close()

    def test_turn(self):
        fo, fi, total, power = self.v.track_forces(5.0, 0.2, 0.0, 20.0, "hard")
        G = 13850 * G0
        self.assertAlmostEqual(fo, (G / 2 + 6925) * 0.07 + 43.28125 + 46.3505625 + 1662 + 12067.124106316589,
                               places=6)
        self.assertAlmostEqual(total, fo + fi, places=9)
        self.assertAlmostEqual(power, fo * 5.3125 + fi * 4.6875, places=6)
        so, si, stotal, _ = self.v.track_forces(5.0, 0.2, 0.0, math.inf, "hard")
        self.assertEqual(so, si)
        self.assertAlmostEqual(stotal, total, places=8)

    def test_per_step_terrain(self):
        outer, inner, total, power = self.v.track_forces([3.0, 3.0], 0.0, 0.0, 0.0, ["hard", "soft"])
        self.assertAlmostEqual(total[1] - total[0], 2 * (1500 + 500), places=8)
        with self.assertRaises(powertrain.InfeasibleError):
            self.v.track_forces(10.0, 0.0, 0.0, 10.0, "hard")
        with self.assertRaises(powertrain.NotFoundError):
            self.v.terrain_id("ice")


if __name__ == "__main__":
    unittest.main()
