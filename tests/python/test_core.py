"""The Python binding: loading, version guard, errors, tables, checks."""
import ctypes
import math
import os
import subprocess
import sys
import unittest

import powertrain
from powertrain import _native

EXAMPLES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "examples", "vehicles")


class TestLoading(unittest.TestCase):
    def test_version(self):
        self.assertRegex(powertrain.__version__, r"^\d+\.\d+\.\d+$")
        self.assertEqual(powertrain.version_number // 10000, _native.EXPECTED_MAJOR)

    def test_every_function_declared(self):
        for name, (restype, argtypes) in _native.FUNCTIONS.items():
            fn = getattr(_native.lib, name)
            self.assertEqual(fn.argtypes, [_native._CHECKED.get(t, t) for t in argtypes], name)

    def test_refuses_other_major(self):
        code = ("import powertrain._native as n\n"
                "n.EXPECTED_MAJOR = 7\n")
        # Re-import in a fresh interpreter with the guard changed before loading.
        script = ("import sys, importlib, types\n"
                  "import powertrain._errors\n"
                  "src = open(%r).read().replace('EXPECTED_MAJOR = 0', 'EXPECTED_MAJOR = 7')\n"
                  "mod = types.ModuleType('powertrain._native'); mod.__package__ = 'powertrain'\n"
                  "try:\n"
                  "    exec(compile(src, 'native', 'exec'), mod.__dict__)\n"
                  "except ImportError as e:\n"
                  "    print('refused:', e)\n" % _native.__file__)
        del code
        out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=os.environ)
        self.assertIn("refused:", out.stdout, out.stderr)
        self.assertIn("needs major version 7", out.stdout)


class TestOpen(unittest.TestCase):
    """Powertrain.open and Cycle.open: the library's one rule for what a user
    names (pt_powertrain_open): a file, a built-in name or a document."""

    def test_forms_build_the_same(self):
        path = os.path.join(EXAMPLES, "paper000_hev.json")
        ref = powertrain.Powertrain.from_file(path).to_json()
        self.assertEqual(powertrain.Powertrain.open(path).to_json(), ref)
        self.assertEqual(powertrain.Powertrain.open("paper000_hev.json", base_dir=EXAMPLES).to_json(), ref)
        with open(path) as f:
            text = f.read()
        self.assertEqual(powertrain.Powertrain.open(text).to_json(), ref)
        import json
        self.assertEqual(powertrain.Powertrain.open(json.loads(text)).to_json(), ref)
        self.assertEqual(powertrain.Powertrain.open("paper001_tmed_phev").to_json(),
                         powertrain.Powertrain.builtin("paper001_tmed_phev").to_json())
        spec = powertrain.Powertrain.open(os.path.join(EXAMPLES, "spec_acura_ilx_2022.json"))
        self.assertEqual(spec.info()["architecture"], "conventional")

    def test_errors_name_what_was_given(self):
        with self.assertRaises(powertrain.PtIOError) as cm:
            powertrain.Powertrain.open("nowhere/car.json")
        self.assertIn("nowhere/car.json: cannot open", cm.exception.message)
        with self.assertRaises(powertrain.NotFoundError) as cm:
            powertrain.Powertrain.open("no_such_car")
        self.assertIn('no built-in powertrain named "no_such_car"', cm.exception.message)
        with self.assertRaises(powertrain.NotFoundError):
            powertrain.Cycle.open("NO_SUCH_CYCLE")

    def test_cycle_forms(self):
        self.assertEqual(len(powertrain.Cycle.open("UDDS")), len(powertrain.Cycle.builtin("UDDS")))
        c = powertrain.Cycle.open('{"type": "cycle", "time_s": [0, 1, 2], "speed_m_s": [0, 1, 0]}')
        self.assertEqual(len(c), 3)


class TestHandles(unittest.TestCase):
    """Each opaque C type has its own handle class (generated from the headers):
    a wrong handle, a plain pointer or an address is refused before the call."""

    def test_wrong_handle_refused(self):
        cycle = powertrain.Cycle.constant(10.0, 5.0)
        with self.assertRaises(ctypes.ArgumentError):  # a pt_cycle where a pt_powertrain is expected
            powertrain.BackwardSimulation(cycle)
        with self.assertRaises(ctypes.ArgumentError):
            _native.lib.pt_powertrain_info(ctypes.byref(ctypes.c_int32()), ctypes.byref(ctypes.c_int32()), cycle._h)
        for untyped in (ctypes.c_void_p(cycle._h.value), cycle._h.value):
            with self.assertRaises(ctypes.ArgumentError):
                _native.lib.pt_cycle_sample_count(untyped)
        with self.assertRaises(ctypes.ArgumentError):  # an out-parameter of another type
            _native.lib.pt_cycle_new_repeat(ctypes.byref(_native.PowertrainHandle()), cycle._h, 2)
        self.assertEqual(_native.lib.pt_cycle_sample_count(cycle._h), len(cycle))

    def test_borrowed_components_typed(self):
        with powertrain.Powertrain.builtin("paper000_hev") as p:
            parts = p.components()
            self.assertIsInstance(parts["engine"]._h, _native.EngineHandle)
            self.assertIsInstance(parts["vehicle"]._h, _native.VehicleHandle)


class TestErrors(unittest.TestCase):
    def test_exception_carries_message(self):
        with self.assertRaises(powertrain.RangeError) as cm:
            powertrain.Table1D([0, 2, 2], [1, 2, 3])
        self.assertEqual(cm.exception.status, "PT_E_RANGE")
        self.assertEqual(cm.exception.message, "table/2: expected a number > 2 (axis must be strictly increasing), got 2")
        self.assertIsInstance(cm.exception, ValueError)

    def test_schema_error(self):
        with self.assertRaises(powertrain.SchemaError) as cm:
            powertrain.check('{"type": "table1d", "x": [0, 1], "y": [1, 2], "extra": 1}')
        self.assertEqual(cm.exception.message, "/extra: unknown key (expected one of: type, x, y, extrapolation)")

    def test_parse_error(self):
        with self.assertRaises(powertrain.ParseError):
            powertrain.check('{"type": ')


class TestTables(unittest.TestCase):
    def test_1d(self):
        with powertrain.Table1D([0, 1, 3], [10, 20, 0], "linear") as t:
            self.assertAlmostEqual(t(0.5), 15.0, places=14)
            self.assertAlmostEqual(t(5.0), -20.0, places=13)
            ys = t([0, 1, 2])
            self.assertEqual([float(v) for v in ys], [10.0, 20.0, 10.0])

    def test_2d(self):
        x, y = [0, 1, 2], [0, 10]
        z = [[2 * a + 3 * b + a * b for b in y] for a in x]
        t = powertrain.Table2D(x, y, z, "refuse")
        self.assertAlmostEqual(t(1.5, 5.0), 2 * 1.5 + 15 + 7.5, places=12)
        with self.assertRaises(powertrain.RangeError):
            t(3.0, 0.0)
        t.close()
        with self.assertRaises(ValueError):
            t(1.0, 1.0)

    def test_from_json(self):
        t = powertrain.Table1D.from_json('{"x": [0, 1], "y": [0, 2]}')
        self.assertTrue(math.isclose(t(0.25), 0.5))

    def test_check_describes(self):
        self.assertEqual(powertrain.check('{"type": "table1d", "x": [0, 1], "y": [0, 2]}'),
                         "table1d: 2 points, x in [0, 1], clamp outside")
        self.assertIn("table1d", powertrain.document_types())

    def test_check_warnings(self):
        light = ('{"type": "vehicle", "mass_kg": 1.7, "wheel_radius_m": 0.32, "drag_coefficient": 0.3, '
                 '"frontal_area_m2": 2.2, "rolling_resistance_coefficient": 0.01}')
        d = powertrain.check(light)
        self.assertTrue(d.startswith("vehicle: wheeled, 1.7 kg"))
        self.assertEqual(d.warnings, ["/mass_kg: 1.7 kg: t given as kg?"])
        self.assertEqual(powertrain.last_warnings(), d.warnings)
        self.assertEqual(powertrain.check('{"type": "table1d", "x": [0, 1], "y": [0, 2]}').warnings, [])
        v = powertrain.Vehicle.from_json(light)  # accepted, with the warning kept for the caller
        self.assertEqual(powertrain.last_warnings(), ["/mass_kg: 1.7 kg: t given as kg?"])
        v.close()
        self.assertEqual(powertrain.check_file(os.path.join(EXAMPLES, "paper000_hev.json")).warnings, [])


if __name__ == "__main__":
    unittest.main()
