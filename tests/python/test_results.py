"""Named results and per-step tables (issue 19 items 12-13): several values
come back as named tuples with their units in the field names, per-step
results as a Table (to_pandas() when pandas is present)."""
import os
import unittest

import powertrain
from powertrain import results

try:
    import pandas
except ImportError:
    pandas = None

VEHICLES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "vehicles")


class TestNamed(unittest.TestCase):
    def test_engine(self):
        e = powertrain.Engine.builtin("engine_si41_geo_1l")
        r = e.rated_power()
        self.assertIsInstance(r, results.RatedPower)
        self.assertAlmostEqual(r.power_w, 41000, delta=500)   # 41 kW at 5700 rpm (the map's notes)
        self.assertAlmostEqual(r.speed_rad_s * 30 / 3.141592653589793, 5700, delta=150)
        p, w = r                                                # still a tuple
        self.assertEqual((p, w), (r.power_w, r.speed_rad_s))
        o = e.optimal_point(10000.0)
        self.assertAlmostEqual(o.speed_rad_s * o.torque_nm, 10000.0, delta=1e-6 * 10000)  # P = w T on the line
        self.assertGreater(o.fuel_rate_g_s, 0)

    def test_battery_cycle_driveline(self):
        b = powertrain.Battery.builtin("battery_nimh6_insight")
        oc = b.open_circuit(0.6)
        self.assertEqual(oc._fields, ("voltage_v", "resistance_discharge_ohm", "resistance_charge_ohm"))
        lim = b.power_limits(0.6)
        self.assertGreater(lim.discharge_w, 0)
        self.assertLess(lim.charge_w, 0)
        c = powertrain.Cycle.builtin("UDDS")
        s = c.sample(20)
        self.assertEqual((s.time_s, s.speed_m_s, s.grade), tuple(s))
        g = powertrain.Gearbox.builtin("gearbox_5speed_paper002")
        eff = g.efficiency(1)
        self.assertLessEqual(eff.forward, 1.0)
        pt = g.input(1, 100.0, 50.0)
        self.assertEqual(pt._fields, ("speed_rad_s", "torque_nm"))

    def test_powertrain(self):
        p = powertrain.Powertrain.builtin("paper000_ev")
        f = p.max_tractive_force("electric", 1, 5.0)
        self.assertEqual(f.limit, "full_load")
        c = p.curve("electric", "tractive_force", gear=1, points=11)
        self.assertEqual(len(c.speed_m_s), len(c.value))
        failures, text = p.check_targets()
        self.assertEqual(p.check_targets().failures, failures)


class TestTables(unittest.TestCase):
    def test_backward_channels(self):
        sim = powertrain.BackwardSimulation.from_file(os.path.join(VEHICLES, "paper000_hev.json"))
        sim.run("UDDS")
        t = sim.channels()
        self.assertIsInstance(t, results.Table)
        self.assertEqual(len(t), len(powertrain.Cycle.builtin("UDDS")) - 1)  # one row per step
        self.assertEqual(len(t.rows()), len(t))
        self.assertEqual(t.rows()[5]["soc"], t["soc"][5])
        if pandas is None:
            with self.assertRaises(ImportError):
                t.to_pandas()
        else:
            df = sim.to_pandas()
            self.assertEqual(list(df.columns), t.columns)
            self.assertEqual(len(df), len(t))
            self.assertEqual(float(df["soc"].iloc[-1]), float(t["soc"][-1]))

    def test_cycle_and_sim(self):
        c = powertrain.Cycle.builtin("UDDS")
        s = c.samples()
        self.assertEqual(s.columns[:3], ["time_s", "speed_m_s", "grade"])
        self.assertEqual(len(s), len(c))
        r = powertrain.Sim(powertrain.Powertrain.builtin("paper000_ev")).run_cycle("UDDS", decimation=100, dt_s=0.01)
        self.assertIsInstance(r["series"], results.Table)
        self.assertAlmostEqual(r["series"]["soc"][-1], r["soc_final"], delta=1e-9)

    def test_unequal_columns_refused(self):
        with self.assertRaises(ValueError):
            results.Table({"a": [1, 2], "b": [1]})


if __name__ == "__main__":
    unittest.main()
