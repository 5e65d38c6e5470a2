"""powertrain.PowertrainDP, optimal_dp() and ecms(): the built-in DP model."""
import os
import unittest

import powertrain

HERE = os.path.dirname(os.path.abspath(__file__))
P2 = os.path.join(HERE, "..", "data", "powertrains", "p2_simple.json")
COMMON = dict(soc_min=0.4, soc_max=0.8, soc0=0.6)


class TestDpModel(unittest.TestCase):
    def test_dp_result(self):
        r = powertrain.optimal_dp(P2, "UDDS", soc_points=61, split_points=11, **COMMON)
        self.assertEqual(r["method"], "dp")
        self.assertEqual(r["stages"], 1369)
        self.assertEqual(r["controls"], 55)
        self.assertEqual(len(r["soc"]), 1370)
        self.assertEqual(len(r["gear"]), 1369)
        self.assertAlmostEqual(r["fuel_kg"] * 1000, r["fuel_g"], places=9)
        self.assertAlmostEqual(sum(r["step_fuel_g"]), r["fuel_g"], places=9)
        # the default final window SOC_0 +- 0.001, whatever the grid
        self.assertLessEqual(abs(r["soc_final"] - 0.6), 0.001 + 1e-12)
        # the SOC-corrected fuel next to the raw fuel: the stored energy taken out as fuel
        self.assertLess(r["battery_stored_change_j"], 0)
        self.assertGreater(r["fuel_corrected_g"], r["fuel_g"])
        self.assertGreater(r["soc_correction_efficiency"], 0.2)
        self.assertLess(r["soc_correction_efficiency"], 0.45)
        self.assertGreater(r["memory_bytes"], 1369 * 55 * 40)
        self.assertGreater(r["solve_time_s"], 0)
        ch = r["channels"]
        self.assertEqual(set(ch), set(powertrain.dpmodel.CHANNELS))
        # the trajectory is feasible everywhere, and the modes are named
        self.assertTrue(all(x == 0 for x in ch["infeasible"]))
        self.assertIn("regen", r["modes"])
        self.assertIn("motor_only", r["modes"])
        for f, rate in zip(r["step_fuel_g"], ch["fuel_rate_g_s"]):
            self.assertAlmostEqual(f, rate * 1.0, places=12)

    def test_threads_and_ecms(self):
        # (the callback route against the built-in one is a C test: its switch is internal)
        with powertrain.PowertrainDP(P2, powertrain.Cycle.builtin("HWFET"), soc_points=201, split_points=21,
                                     **COMMON) as m:
            a = m.solve()
            m.set(threads=2)
            c = m.solve()
            self.assertEqual(a["fuel_g"], c["fuel_g"])
            self.assertEqual(list(a["soc"]), list(c["soc"]))
            m.set(final_tolerance=0.002)
            d = m.solve()
            e = m.ecms()
            self.assertEqual(e["method"], "ecms")
            self.assertLessEqual(abs(e["soc_final"] - 0.6), m.get("ecms_tolerance"))
            self.assertLessEqual(d["fuel_g"], e["fuel_g"])
            self.assertGreater(e["equivalence_factor"], 1.0)
            fixed = m.ecms(s=e["equivalence_factor"])
            self.assertEqual(fixed["fuel_g"], e["fuel_g"])
            # ECMS carries the correction too; with the efficiency given, the figure follows it:
            # fuel - dE / (eta LHV), so two efficiencies give corrections in inverse ratio
            m.set(soc_correction_eff=0.3)
            e3 = m.ecms(s=e["equivalence_factor"])
            m.set(soc_correction_eff=0.4)
            e4 = m.ecms(s=e["equivalence_factor"])
            self.assertEqual(e3["soc_correction_efficiency"], 0.3)
            self.assertAlmostEqual((e3["fuel_corrected_g"] - e3["fuel_g"]) * 0.3,
                                   (e4["fuel_corrected_g"] - e4["fuel_g"]) * 0.4, places=9)
            self.assertEqual(e3["battery_stored_change_j"], e4["battery_stored_change_j"])

    def test_engine_starts_and_shifts(self):
        # paper 001's plug-in hybrid counts 0.3 g a start; the DP prices them
        phev = os.path.join(HERE, "..", "..", "examples", "vehicles", "paper001_tmed_phev.json")
        with powertrain.PowertrainDP(phev, "UDDS", soc_points=61, split_points=11, soc0=0.5) as m:
            self.assertEqual(m.get("start_fuel_g"), 0.3)
            priced = m.solve()
            m.set(start_fuel_g=0.0)
            free = m.solve()
            self.assertEqual(priced["dp_modes"], 2)
            self.assertEqual(free["dp_modes"], 1)
            self.assertLess(priced["engine_starts"], free["engine_starts"])
            # optimality: the unpriced optimum with its starts paid is no cheaper (0.5 % grid allowance)
            self.assertLessEqual(priced["fuel_g"], (free["fuel_g"] + 0.3 * free["engine_starts"]) * 1.005)
            self.assertAlmostEqual(sum(priced["step_fuel_g"]), priced["fuel_g"], places=9)
            on = priced["channels"]["engine_on"]
            starts = sum(1 for k, x in enumerate(on) if x > 0.5 and (k == 0 or on[k - 1] < 0.5))
            self.assertEqual(starts, priced["engine_starts"])
            m.set(shift_cost_g=0.5)
            shifted = m.solve()
            self.assertEqual(shifted["dp_modes"], 6)
            self.assertLess(shifted["gear_shifts"], free["gear_shifts"] / 2)
        # a built-in name, as the command-line tool takes it
        by_name = powertrain.optimal_dp("paper001_tmed_phev", "UDDS", soc_points=61, split_points=11, soc0=0.5)
        self.assertEqual(by_name["fuel_g"], priced["fuel_g"])

    def test_progress_cancel_and_infeasible(self):
        calls = []
        with powertrain.PowertrainDP(P2, "UDDS", **COMMON) as m:
            with self.assertRaises(powertrain.PowertrainError) as cm:
                m.solve(progress=lambda done, total: calls.append(done) or done >= 5)
            self.assertIn("cancelled", str(cm.exception))
            self.assertEqual(len(calls), 5)
        short = powertrain.Cycle.from_arrays([0, 30, 60], [0, 11, 0])
        with powertrain.PowertrainDP(P2, short, soc_min=0.4, soc_max=0.8, soc0=0.45, final_min=0.79,
                                     final_max=0.8) as m:
            with self.assertRaises(powertrain.PowertrainError) as cm:
                m.solve()
            self.assertIn("the final window cannot be reached", str(cm.exception))
            self.assertEqual(m.infeasibility(), (0, "feasible"))
        with self.assertRaises(KeyError):
            powertrain.PowertrainDP(P2, "UDDS", soc_pionts=61)
        with self.assertRaises(powertrain.PowertrainError):
            powertrain.PowertrainDP(P2, "UDDS", soc_points=1)


if __name__ == "__main__":
    unittest.main()
