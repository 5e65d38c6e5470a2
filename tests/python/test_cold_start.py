"""The engine's thermal state and the FTP-75 through the binding: a cold start
against the hot run, the heat balance, EPA's weighting by hand on the bags and
on a hand example, parameters and their errors."""
import math
import os
import sys
import unittest

import powertrain
from powertrain import BackwardSimulation

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
CONV = os.path.join(ROOT, "tests", "data", "powertrains", "conventional_simple.json")
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import validate_epa  # noqa: E402  (its ftp_composite: EPA's formula written out)


class TestColdStart(unittest.TestCase):
    def test_hot_default_and_cold_run(self):
        with BackwardSimulation.from_file(CONV) as sim:
            hot = sim.run("UDDS")
            self.assertEqual(hot["engine_thermal"]["model"], "hot")
            self.assertEqual(sim.get_param("engine_thermal"), 0.0)
            self.assertTrue(all(t == 90.0 for t in sim.channel("engine_temp_c")))
            cold = sim.run("UDDS", engine_temp_c=20.0)
            th = cold["engine_thermal"]
            self.assertEqual(th["model"], "lumped")
            self.assertEqual(sim.channel("engine_temp_c")[0], 20.0)
            # the extra fuel is the cold-fuel figure (same points, friction added), within rounding
            self.assertAlmostEqual(cold["fuel_g"] - hot["fuel_g"], th["engine_cold_fuel_g"], delta=1e-9 * cold["fuel_g"])
            self.assertGreater(th["engine_cold_fuel_g"], 0.0)
            # heat in = stored + ambient + radiator; stored = C (T_end - T_0)
            rest = th["engine_heat_stored_j"] + th["engine_heat_ambient_j"] + th["engine_heat_radiator_j"]
            self.assertAlmostEqual(th["engine_heat_in_j"], rest, delta=1e-9 * th["engine_heat_in_j"])
            self.assertAlmostEqual(th["engine_heat_stored_j"],
                                   th["heat_capacity_j_k"] * (th["engine_temp_final_c"] - 20.0), delta=1e-3)
            self.assertLess(cold["energy_audit"]["rel_error"], 1e-9)
            sim.set_param("engine_thermal", 0)
            self.assertEqual(sim.run("UDDS")["fuel_g"], hot["fuel_g"])

    def test_ftp75(self):
        with BackwardSimulation.from_file(CONV) as sim:
            f = sim.ftp75()
            mine = validate_epa.ftp_composite(f["bag1_fuel_g"], f["bag2_fuel_g"], f["bag3_fuel_g"],
                                              f["bag1_distance_m"], f["bag2_distance_m"], f["bag3_distance_m"])
            self.assertAlmostEqual(f["composite_fuel_g_per_km"], 1000.0 * mine, delta=1e-12 * f["composite_fuel_g_per_km"])
            self.assertGreater(f["bag1_fuel_g"], f["bag3_fuel_g"])
            self.assertGreater(f["cold_start_share"], 0.0)
            self.assertEqual(f["soak_s"], 600)
            # a longer soak: a colder bag 3 and more fuel in it
            g = sim.ftp75(soak_s=3600)
            self.assertLess(g["temp_bag3_start_c"], f["temp_bag3_start_c"])
            self.assertGreater(g["bag3_fuel_g"], f["bag3_fuel_g"])
            # channels after ftp75 are the cold bags 1 + 2
            self.assertEqual(len(sim.channel("engine_temp_c")), 1369)

    def test_weighting_hand_example(self):
        # bag 1 cold 300 g over 5.8 km, bag 2 290 g over 6.2 km, bag 3 250 g over 5.8 km:
        # 0.43 * 590/12.0 + 0.57 * 540/12.0 = 21.141667 + 25.65 = 46.791667 g/km
        self.assertAlmostEqual(validate_epa.ftp_composite(300, 290, 250, 5.8, 6.2, 5.8), 46.791666666666667,
                               places=12)

    def test_errors(self):
        with BackwardSimulation.from_file(CONV) as sim:
            with self.assertRaises(powertrain.RangeError) as cm:
                sim.set_param("engine_temp_initial_c", math.nan)
            self.assertIn("engine_temp_initial_c = nan: expected a number in [-50, 150]", str(cm.exception))
            with self.assertRaises(powertrain.RangeError):
                sim.run("UDDS", engine_temp_c=math.inf)
            with self.assertRaises(KeyError):
                sim.set_param("soak_temp", 20)
        with BackwardSimulation.from_file(os.path.join(ROOT, "examples", "vehicles", "paper000_ev.json")) as sim:
            with self.assertRaises(powertrain.UnsupportedError):
                sim.ftp75()


if __name__ == "__main__":
    unittest.main()
