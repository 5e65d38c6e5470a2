"""The binding's tables come from the library's (powertrain/param.h): every
family read at import, the modules' name -> id tables equal to them, a
sizing point read with the library's count, bounds raised with the
parameter's name, and no hand-copied ids or offsets left in the sources."""
import ctypes
import glob
import math
import os
import re
import unittest

import powertrain
import powertrain.sizing as sizing
from powertrain import backward, batch, dp, dpmodel, sim
from powertrain._native import lib
from powertrain._params import FAMILIES, INTEGER, NAN_OK, SETTABLE, family

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")
PKG = os.path.join(ROOT, "bindings", "python", "powertrain")
HETV = os.path.join(ROOT, "examples", "vehicles", "paper002_hetv.json")
P2 = os.path.join(ROOT, "tests", "data", "powertrains", "p2_simple.json")


class TestParams(unittest.TestCase):
    def test_families(self):
        self.assertEqual(len(FAMILIES), 30)
        for key, fam in FAMILIES.items():
            self.assertGreater(fam.count, 0, key)
            self.assertEqual(len(set(fam.ids)), fam.count, key)           # names unique
            self.assertEqual(len(set(fam.ids.values())), fam.count, key)  # ids unique
            for e in fam.entries:
                self.assertTrue(e.symbol.startswith("PT_") and e.doc, e)
                if e.flags & SETTABLE:
                    self.assertLessEqual(e.lo, e.hi, e)
                    if e.default is not None:
                        self.assertTrue(e.lo <= e.default <= e.hi, e)
                else:
                    self.assertTrue(math.isnan(e.lo) and math.isnan(e.hi) and e.default is None, e)

    def test_modules_use_the_tables(self):
        self.assertEqual(dp.PARAMS, family("dp_param").ids)
        self.assertEqual(dp.PARAMS["memory_limit"], 13)  # stable ABI, as dp.h lists it
        self.assertEqual(dpmodel.PARAMS["soc0"], dpmodel.PARAMS["soc_initial"])
        self.assertEqual(len(dpmodel.FIGURES), family("dpmodel_figure").count)
        self.assertEqual(dpmodel.SERIES_OP, 16)
        self.assertEqual(sizing.COUNT, 26)
        self.assertEqual(sizing.MODES, ["standstill", "engine_only", "motor_only", "hybrid", "charging", "regen",
                                        "braking"])
        self.assertEqual(sizing.PARAMETERS["motor_torque"], 3)
        # the per-object name functions of the C API answer the same
        for i, n in enumerate(sim.OUTPUTS):
            self.assertEqual(lib.pt_sim_output_name(i).decode(), n)
        for i, n in enumerate(backward.FIGURES):
            self.assertEqual(lib.pt_backward_figure_name(i).decode(), n)
        self.assertEqual(batch.COLUMNS[0], "fuel_g")
        # reason 8 (a tracked vehicle's turn) is in pt_op_reason now, and so in the binding
        from powertrain.results import OP_REASONS
        self.assertEqual(OP_REASONS[8], "turn_not_drivable")
        self.assertEqual(dpmodel.MODES[6], "braking")

    def test_sizing_point_by_the_library_count(self):
        c = sizing.configuration(HETV, "UDDS", 0.8)
        self.assertEqual(set(c["mode_steps"]), set(sizing.MODES))
        self.assertAlmostEqual(c["displacement_factor"], 0.8, places=12)
        # a buffer one short is refused by the library: COUNT is its count
        with sizing.Sizing(HETV, "UDDS") as s:
            buf = (ctypes.c_double * (sizing.COUNT - 1))()
            self.assertNotEqual(lib.pt_sizing_configuration(buf, sizing.COUNT - 1, s._h, 0.8, math.nan), 0)

    def test_bounds_raise_naming_the_parameter(self):
        e = family("dpmodel_param").entry("split_points")
        self.assertTrue(e.flags & INTEGER and not e.flags & NAN_OK)
        with self.assertRaises(powertrain.RangeError) as cm:
            powertrain.PowertrainDP(P2, "UDDS", split_points=e.hi + 1)
        self.assertIn("PT_DPM_SPLIT_POINTS: expected an integer in [1, 10001]", str(cm.exception))
        with self.assertRaises(KeyError):
            family("dpmodel_param").entry("no_such")

    def test_no_hand_copied_ids(self):
        bad = []
        for path in sorted(glob.glob(os.path.join(PKG, "*.py"))):
            if os.path.basename(path) == "_signatures.py":
                continue
            for n, line in enumerate(open(path, encoding="utf-8"), 1):
                if re.search(r"\bCOUNT\s*=\s*\d|\bv\[\d+\s*\+|^\s*PARAMS\s*=\s*\{\s*\"\w+\":\s*\d", line):
                    bad.append("%s:%d: %s" % (os.path.basename(path), n, line.strip()))
        self.assertEqual(bad, [])


if __name__ == "__main__":
    unittest.main()
