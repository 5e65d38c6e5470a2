"""powertrain.Battery: eq. 11-13 hand values, limits, arrays, scaling, round trip, errors."""
import math
import unittest

import powertrain

HAND = ('{"type": "battery", "soc": [0, 0.5, 1], "voc_v": [10, 12, 13], "r_dis_ohm": [0.02, 0.01, 0.01],'
        ' "r_chg_ohm": [0.03, 0.02, 0.01], "capacity_ah": 5, "coulombic_efficiency": 0.9,'
        ' "modules_in_series": 10, "strings_in_parallel": 2, "min_voltage_v": 8, "max_voltage_v": 14,'
        ' "max_discharge_current_a": 100, "max_charge_current_a": 50}')


class TestBattery(unittest.TestCase):
    def test_hand_values(self):
        with powertrain.Battery.from_json(HAND) as b:
            self.assertEqual(b.open_circuit(0.5), (120.0, 0.05, 0.1))
            i = b.current(0.5, 10000.0)
            self.assertAlmostEqual(i, (120.0 - math.sqrt(12400.0)) / 0.1, delta=1e-10)
            self.assertAlmostEqual(b.terminal_voltage(0.5, i) * i, 10000.0, delta=1e-9)
            self.assertEqual(list(b.terminal_voltage([0.5, 0.5], [i, -40.0])), [b.terminal_voltage(0.5, i), 124.0])
            self.assertAlmostEqual(b.soc_step(10.0, 36.0), -0.01, delta=1e-16)
            self.assertAlmostEqual(b.soc_step(-10.0, 36.0), 0.009, delta=1e-16)
            self.assertEqual(b.power_limits(0.5), (22000.0, -13000.0))
            self.assertAlmostEqual(b.energy(0.0, 1.0), 4.23e6, delta=1e-6)
            self.assertEqual(b.param("capacity_ah"), 10.0)
            with self.assertRaises(powertrain.InfeasibleError) as cm:
                b.current(0.5, 80000.0)
            self.assertEqual(cm.exception.message, "battery: power = 80000 W is beyond the largest discharge power "
                                                   "Voc^2/(4R) = 72000 W at SOC 0.5")
            with self.assertRaises(powertrain.NotFoundError):
                b.param("max_charge_power_w")

    def test_arrays(self):
        with powertrain.Battery.builtin("battery_nimh6_insight") as b:
            socs = [0.2, 0.5, 0.8]
            powers = [5000.0, -3000.0, 0.0]
            cur = list(b.current(socs, powers))
            for k in range(3):
                self.assertEqual(cur[k], b.current(socs[k], powers[k]))
            c, flags = b.current([0.5, 1.5], [1e7, 1.0], strict=False)
            self.assertEqual(list(flags), [1, 4])
            ds = list(b.soc_step([6.0, -6.0], 3600.0))
            self.assertAlmostEqual(ds[0], -1.0, delta=1e-15)
            self.assertAlmostEqual(ds[1], 0.905, delta=1e-15)
            hi, lo = b.power_limits([0.1, 0.9])
            self.assertGreater(hi[0], 0.0)
            self.assertLess(lo[1], 0.0)

    def test_scaling_and_round_trip(self):
        with powertrain.Battery.builtin("battery_li7_saft") as b, b.scaled_capacity(2.0) as c, b.with_series(50) as s:
            v, rd, rc = b.open_circuit(0.4)
            v2, rd2, _ = c.open_circuit(0.4)
            self.assertEqual(v, v2)
            self.assertAlmostEqual(rd2, rd / 2, delta=1e-15)
            self.assertAlmostEqual(s.open_circuit(0.4)[0], 2 * v, delta=1e-12)
            text = c.to_json()
            with powertrain.Battery.from_json(text) as r:
                self.assertEqual(r.to_json(), text)

    def test_errors(self):
        with self.assertRaises(powertrain.RangeError) as cm:
            powertrain.Battery.from_json('{"soc": [0.1, 1], "voc_v": [1, 2], "r_dis_ohm": [1, 1], '
                                         '"r_chg_ohm": [1, 1], "capacity_ah": 1, "max_voltage_v": 3}')
        self.assertEqual(cm.exception.message, "/soc/0: expected 0 (the axis spans SOC 0 to 1), got 0.1")
        self.assertIn("battery", powertrain.document_types())


if __name__ == "__main__":
    unittest.main()
