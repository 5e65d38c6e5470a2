"""powertrain.Motor: hand values of eq. 10, envelope, inverse, arrays, scaling, round trip, errors."""
import math
import unittest

import powertrain

PAPER000 = ('{"type": "motor", "rated_power_w": 70000, "peak_power_w": 120000, '
            '"base_speed_rad_s": 314.1592653589793, "max_speed_rad_s": 837.7580409572781, "efficiency": 0.9}')


class TestMotor(unittest.TestCase):
    def test_envelope_and_eq10(self):
        with powertrain.Motor.from_json(PAPER000) as m:
            wb = 3000 * math.pi / 30
            self.assertAlmostEqual(m.max_torque(wb) * wb, 120000.0, delta=1e-9)
            self.assertAlmostEqual(m.min_torque(2 * wb, "continuous"), -35000.0 / wb, delta=1e-12)
            self.assertAlmostEqual(m.electric_power(300.0, 200.0), 60000.0 / 0.9, delta=1e-9)
            self.assertAlmostEqual(m.electric_power(300.0, -200.0), -54000.0, delta=1e-9)
            self.assertAlmostEqual(m.torque_from_power(300.0, -54000.0), -200.0, delta=1e-10)
            with self.assertRaises(powertrain.RangeError) as cm:
                m.max_torque(900.0)
            self.assertEqual(cm.exception.message,
                             "motor: speed = 900 rad/s is beyond the maximum speed 837.7580409572781 rad/s")
            with self.assertRaises(ValueError):
                m.max_torque(1.0, "sometimes")

    def test_builtin_arrays(self):
        with powertrain.Motor.builtin("motor_pm25_mannesmann_sachs") as m:
            w = [0.0, 100.0, 300.0, 600.0]
            t = [100.0, -50.0, 60.0, 20.0]
            p = list(m.electric_power(w, t))
            for k in range(4):
                self.assertEqual(p[k], m.electric_power(w[k], t[k]))
                self.assertGreaterEqual(p[k] - w[k] * t[k], 0.0)  # losses >= 0
            back = list(m.torque_from_power(w[1:], p[1:]))
            for k in range(3):
                self.assertAlmostEqual(back[k], t[k + 1], delta=1e-9)
            powers, flags = m.electric_power([300.0, 700.0], [200.0, 1.0], strict=False)
            self.assertEqual(list(flags), [1, 2])
            with self.assertRaises(powertrain.InfeasibleError):
                m.electric_power([300.0], [200.0])
            self.assertEqual(m.max_torque([0.0])[0], m.max_torque(0.0))
            self.assertAlmostEqual(m.max_torque(0.0), 153.6, delta=1e-12)

    def test_scaling_and_round_trip(self):
        with powertrain.Motor.builtin("motor_pm25_mannesmann_sachs") as m, m.scaled(2.0, 1.5) as s:
            self.assertAlmostEqual(s.max_torque(150.0), 2 * m.max_torque(100.0), delta=1e-12)
            self.assertAlmostEqual(s.param("peak_power_w"), 3 * m.param("peak_power_w"), delta=1e-6)
            text = s.to_json()
            with powertrain.Motor.from_json(text) as r:
                self.assertEqual(r.to_json(), text)
        m.close()
        with self.assertRaises(ValueError):
            m.max_torque(0.0)  # closed

    def test_errors(self):
        with self.assertRaises(powertrain.SchemaError) as cm:
            powertrain.Motor.from_json('{"type": "motor", "efficiency": 0.9}')
        self.assertTrue(cm.exception.message.startswith("(root): expected an envelope"))
        with self.assertRaises(powertrain.NotFoundError):
            powertrain.Motor.builtin("motor_nope")
        self.assertIn("motor", powertrain.document_types())
        self.assertTrue(powertrain.check(PAPER000).startswith("motor (power envelope, constant efficiency)"))


if __name__ == "__main__":
    unittest.main()
