"""powertrain.fmu: the export from Python (archive layout and CRCs read by
zipfile, the variable list against the stepping API's tables, the
refusals), and the FMU driven through ctypes as a Python bench would,
against powertrain.Sim bit for bit."""
import ctypes
import json
import os
import tempfile
import unittest
import zipfile

import powertrain
import powertrain.fmu as fmu
import powertrain.sim as psim

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "powertrains")
P2 = os.path.join(DATA, "p2_simple.json")


class TestFmu(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.tmp.cleanup()

    def test_archive(self):
        for version, plat in ((3, "x86_64-linux"), (2, "linux64")):
            path = fmu.export("paper000_hev", os.path.join(self.tmp.name, "car%d.fmu" % version), fmi=version)
            with zipfile.ZipFile(path) as z:
                self.assertIsNone(z.testzip())  # every CRC-32
                names = set(z.namelist())
                for entry in ("modelDescription.xml", "binaries/%s/powertrain.so" % plat,
                              "binaries/%s/libcjson.so.1" % plat, "resources/vehicle.json",
                              "documentation/licenses/cJSON.txt", "documentation/licenses/libpowertrain.txt"):
                    self.assertIn(entry, names)
                doc = json.loads(z.read("resources/vehicle.json"))
                self.assertEqual(doc["type"], "powertrain")
                self.assertIn("MIT License", z.read("documentation/licenses/cJSON.txt").decode())
        # a dict and a Powertrain are vehicles too
        with open(P2) as f:
            fmu.export(json.load(f), os.path.join(self.tmp.name, "dict.fmu"))
        with powertrain.Powertrain.from_file(P2) as p:
            fmu.export(p, os.path.join(self.tmp.name, "object.fmu"), fmi=2, step_s=0.05)

    def test_variables(self):
        vs = fmu.variables(P2)
        names = [v["name"] for v in vs]
        self.assertEqual(len(names), len(set(names)))
        by = {v["name"]: v for v in vs}
        self.assertEqual(by["time"]["causality"], "independent")
        self.assertEqual([v["name"] for v in vs if v["causality"] == "input"], psim.INPUTS)
        self.assertEqual([v["name"] for v in vs if v["causality"] == "parameter"], psim.PARAMS[1:])  # not dt_s
        outs = [n + "_out" if n in psim.INPUTS else n for n in psim.OUTPUTS]
        self.assertEqual([v["name"] for v in vs if v["causality"] == "output"], outs)
        self.assertEqual(by["speed_m_s"]["unit"], "m/s")
        self.assertEqual(by["engine_torque_nm"]["unit"], "N.m")
        self.assertEqual(by["gear"]["variability"], "discrete")
        self.assertEqual(by["target_speed_m_s"]["start"], -1.0)
        with powertrain.Sim.from_file(P2) as s:
            self.assertEqual(by["initial_soc"]["start"], s.get_param("initial_soc"))
        table = fmu.variables_markdown(P2)
        self.assertEqual(table.count("\n"), len(vs) + 2)
        self.assertEqual(len(fmu.variables(P2, fmi=2)), len(vs) - 1)  # FMI 2 has no time variable

    def test_docs_table_current(self):
        """docs/fmu.md's variable table is the generated one."""
        doc = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "docs", "fmu.md")
        with open(doc) as f:
            text = f.read()
        begin = text.index("<!-- variables: begin")
        table = text[text.index("\n", begin) + 1:text.index("<!-- variables: end -->")]
        self.assertEqual(table.strip(), fmu.variables_markdown("paper001_tmed_phev").strip(),
                         "regenerate with: python3 -m powertrain.fmu variables paper001_tmed_phev")

    def test_refusals(self):
        out = os.path.join(self.tmp.name, "x.fmu")
        with self.assertRaisesRegex(powertrain.RangeError, "fmi_version: expected 2 or 3, got 4"):
            fmu.export(P2, out, fmi=4)
        with self.assertRaisesRegex(powertrain.RangeError, r"step_s: expected a communication step in \[0.0001, 60\]"):
            fmu.export(P2, out, step_s=0.0)
        with self.assertRaises(powertrain.PtIOError):
            fmu.export(P2, os.path.join(self.tmp.name, "no", "such", "dir.fmu"))
        self.assertFalse(os.path.exists(out))
        # an override naming a folder without the binaries is obeyed: not found, the place named
        old = os.environ.get("PT_FMU_DIR")
        os.environ["PT_FMU_DIR"] = "/nonexistent"
        try:
            with self.assertRaisesRegex(powertrain.NotFoundError, r"the FMI 3 binary is not found \(tried "
                                        r"/nonexistent/pt_fmi3.so; set PT_FMU_DIR"):
                fmu.export(P2, out)
        finally:
            if old is None:
                del os.environ["PT_FMU_DIR"]
            else:
                os.environ["PT_FMU_DIR"] = old

    def test_bench_through_ctypes(self):
        """fmi3 calls from Python, as FMPy makes them: 300 steps of the
        built-in driver towards 15 m/s, every output equal to powertrain.Sim's."""
        path = fmu.export(P2, os.path.join(self.tmp.name, "p2.fmu"))
        d = os.path.join(self.tmp.name, "p2")
        with zipfile.ZipFile(path) as z:
            z.extractall(d)
        token = fmu.model_description(P2).split('instantiationToken="')[1].split('"')[0]
        so = ctypes.CDLL(os.path.join(d, "binaries", "x86_64-linux", "powertrain.so"))
        so.fmi3InstantiateCoSimulation.restype = ctypes.c_void_p
        so.fmi3InstantiateCoSimulation.argtypes = [ctypes.c_char_p] * 3 + [ctypes.c_bool] * 4 + [
            ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p, ctypes.c_void_p, ctypes.c_void_p]
        for fn in ("fmi3EnterInitializationMode", "fmi3ExitInitializationMode", "fmi3DoStep", "fmi3GetFloat64",
                   "fmi3SetFloat64", "fmi3Terminate", "fmi3FreeInstance"):
            getattr(so, fn).restype = ctypes.c_int
        so.fmi3EnterInitializationMode.argtypes = [ctypes.c_void_p, ctypes.c_bool, ctypes.c_double, ctypes.c_double,
                                                   ctypes.c_bool, ctypes.c_double]
        so.fmi3ExitInitializationMode.argtypes = [ctypes.c_void_p]
        so.fmi3DoStep.argtypes = [ctypes.c_void_p, ctypes.c_double, ctypes.c_double, ctypes.c_bool] + [ctypes.c_void_p] * 4
        so.fmi3GetFloat64.argtypes = [ctypes.c_void_p, ctypes.c_void_p, ctypes.c_size_t, ctypes.c_void_p, ctypes.c_size_t]
        so.fmi3SetFloat64.argtypes = so.fmi3GetFloat64.argtypes
        so.fmi3Terminate.argtypes = [ctypes.c_void_p]
        so.fmi3FreeInstance.argtypes = [ctypes.c_void_p]
        so.fmi3FreeInstance.restype = None
        inst = so.fmi3InstantiateCoSimulation(b"car", token.encode(), (d + "/resources/").encode(), False, False,
                                              False, False, None, 0, None, None, None)
        self.assertTrue(inst)
        vr = {v["name"]: v["value_reference"] for v in fmu.variables(P2)}
        outs = [n + "_out" if n in psim.INPUTS else n for n in psim.OUTPUTS]
        out_vr = (ctypes.c_uint32 * len(outs))(*[vr[n] for n in outs])
        values = (ctypes.c_double * len(outs))()
        self.assertEqual(so.fmi3EnterInitializationMode(inst, False, 0.0, 0.0, False, 0.0), 0)
        self.assertEqual(so.fmi3ExitInitializationMode(inst), 0)
        target = (ctypes.c_uint32 * 1)(vr["target_speed_m_s"])
        speed = (ctypes.c_double * 1)(15.0)
        self.assertEqual(so.fmi3SetFloat64(inst, target, 1, speed, 1), 0)
        with powertrain.Sim.from_file(P2) as s:
            s.setup(dt_s=0.01)
            s.initialise()
            s.set("target_speed_m_s", 15.0)
            for k in range(300):
                self.assertEqual(so.fmi3DoStep(inst, k * 0.01, 0.01, False, None, None, None, None), 0)
                s.step()
                self.assertEqual(so.fmi3GetFloat64(inst, out_vr, len(outs), values, len(outs)), 0)
                self.assertEqual(list(values), [s.get()[n] for n in psim.OUTPUTS])
        self.assertGreater(values[psim.OUTPUTS.index("speed_m_s")], 5.0)
        self.assertEqual(so.fmi3Terminate(inst), 0)
        so.fmi3FreeInstance(inst)


if __name__ == "__main__":
    unittest.main()
