"""A vehicle from a spec sheet (powertrain.spec_to_powertrain, powertrain_from_spec)."""
import json
import os
import unittest

import powertrain

HERE = os.path.dirname(os.path.abspath(__file__))
SPEC = os.path.join(HERE, "..", "..", "examples", "vehicles", "spec_acura_ilx_2022.json")


class TestSpec(unittest.TestCase):
    def setUp(self):
        with open(SPEC) as f:
            self.spec = json.load(f)

    def test_document(self):
        doc = powertrain.spec_to_powertrain(self.spec)
        self.assertEqual(doc["architecture"], "conventional")
        self.assertAlmostEqual(doc["vehicle"]["mass_kg"], 3375 * 0.45359237, delta=1e-9)
        self.assertEqual(len(doc["gearbox"]["ratios"]), 8)
        self.assertIsInstance(doc["defaults_notes"], list)
        # the same from text and bytes
        self.assertEqual(powertrain.spec_to_powertrain(json.dumps(self.spec)), doc)

    def test_runs(self):
        with powertrain.powertrain_from_spec(self.spec) as car:
            with powertrain.BackwardSimulation(car) as sim:
                s = sim.run("HWFET")
                self.assertLess(abs(s["co2_g_per_km"] * 1.609344 / 177.16 - 1.0), 0.10)

    def test_bad(self):
        bad = dict(self.spec)
        del bad["axle_ratio"]
        with self.assertRaises(powertrain.SchemaError) as cm:
            powertrain.powertrain_from_spec(bad)
        self.assertIn("/axle_ratio: required key is missing", str(cm.exception))


DATA = os.path.join(HERE, "..", "data", "spec")


class TestSpecElectric(unittest.TestCase):
    """The hybrid and BEV variants (docs/json.md "spec_sheet", "powertrain")."""

    def load(self, name):
        with open(os.path.join(DATA, name)) as f:
            return json.load(f)

    def test_bev(self):
        spec = self.load("spec_generic_bev.json")
        doc = powertrain.spec_to_powertrain(spec)
        self.assertEqual(doc["architecture"], "bev")
        self.assertNotIn("engine", doc)
        self.assertTrue(any(n.startswith("reduction ratio") for n in doc["defaults_notes"]))
        with powertrain.powertrain_from_spec(spec) as car:
            with powertrain.BackwardSimulation(car) as sim:
                s = sim.run("UDDS")
                self.assertEqual(s["misses"]["count"], 0)
                # inside the band by hand of tests/unit/test_spec_electric.c
                self.assertTrue(10.95 < s["electric_kwh_per_100km"] < 22.95)

    def test_hybrid(self):
        spec = self.load("spec_generic_hybrid.json")
        doc = powertrain.spec_to_powertrain(spec)
        self.assertEqual(doc["architecture"], "p2")
        self.assertEqual(doc["control"]["strategy"], "rule_based")
        self.assertNotIn("torque_converter", doc["gearbox"])

    def test_bad(self):
        spec = self.load("spec_generic_bev.json")
        del spec["battery_usable_kwh"]
        with self.assertRaises(powertrain.SchemaError) as cm:
            powertrain.powertrain_from_spec(spec)
        self.assertIn("/battery_usable_kwh: required key is missing", str(cm.exception))


if __name__ == "__main__":
    unittest.main()
