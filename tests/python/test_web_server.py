"""The workbench server (powertrain.web) under requests it must refuse:
oversized bodies, paths outside what it serves, methods it does not use,
malformed JSON and requests: each a 4xx with a JSON message, and the server
still answers afterwards. Also what its API computes is the library's own
figure (the performance report is pt_perf_report_json). Standard library
only: http.client against a server on a free port of 127.0.0.1."""
import http.client
import json
import os
import socket
import threading
import unittest

import powertrain
from powertrain import web
from powertrain.web import api, fields

HERE = os.path.dirname(os.path.abspath(__file__))
HEV = os.path.join(HERE, "..", "..", "examples", "vehicles", "paper000_hev.json")


class ServerCase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(HEV, encoding="utf-8") as f:
            cls.doc = json.load(f)
        cls.srv = web.make_server("127.0.0.1", 0, node_modules=os.path.join(HERE, "no-node-modules"),
                                  initial={"name": "paper000_hev.json", "document": cls.doc})
        cls.port = cls.srv.server_address[1]
        cls.thread = threading.Thread(target=cls.srv.serve_forever, daemon=True)
        cls.thread.start()

    @classmethod
    def tearDownClass(cls):
        cls.srv.shutdown()
        cls.srv.server_close()

    def request(self, method, path, body=None, headers=None):
        c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=30)
        try:
            c.request(method, path, body=body, headers=headers or {})
            r = c.getresponse()
            data = r.read()
            return r.status, r.getheader("Content-Type") or "", data
        finally:
            c.close()

    def post(self, path, obj):
        status, ctype, data = self.request("POST", path, json.dumps(obj).encode(),
                                           {"Content-Type": "application/json"})
        self.assertTrue(ctype.startswith("application/json"), ctype)
        return status, json.loads(data)

    def assert_refused(self, status, ctype, data, code, pattern):
        self.assertEqual(status, code, data)
        self.assertTrue(ctype.startswith("application/json"), ctype)
        msg = json.loads(data)["error"]
        self.assertRegex(msg, pattern)
        return msg

    def assert_alive(self):
        status, out = self.post("/api/catalogue", {})
        self.assertEqual(status, 200)
        self.assertIn("paper000_hev", [v["name"] for v in out["vehicles"]])


class TestRefusals(ServerCase):
    def test_oversized_body_refused_unread(self):
        # the limit is announced by Content-Length: the server answers 413 without reading the body
        s = socket.create_connection(("127.0.0.1", self.port), timeout=30)
        try:
            s.sendall(b"POST /api/analyse HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\n"
                      b"Content-Length: %d\r\n\r\n" % (web.MAX_BODY + 1))
            reply = b""
            while True:  # the server answers and closes the connection
                chunk = s.recv(4096)
                if not chunk:
                    break
                reply += chunk
        finally:
            s.close()
        self.assertTrue(reply.startswith(b"HTTP/1.1 413"), reply[:80])
        self.assertIn(b"the limit is %d" % web.MAX_BODY, reply)
        self.assert_alive()

    def test_oversized_body_sent(self):
        big = b'{"document": "' + b"x" * (web.MAX_BODY + 10) + b'"}'
        try:
            status, ctype, data = self.request("POST", "/api/analyse", big, {"Content-Type": "application/json"})
        except (BrokenPipeError, ConnectionResetError):
            status = None  # the server closed before the whole body was sent: refused too
        if status is not None:
            self.assert_refused(status, ctype, data, 413, "the limit is")
        self.assert_alive()

    def test_path_traversal(self):
        for path in ("/static/../server.py", "/static/%2e%2e/server.py", "/static/..%2fapi.py",
                     "/static/../../__init__.py", "/static//etc/passwd", "/../../etc/passwd",
                     "/vendor/uplot/../../../../etc/passwd", "/vendor/uplot/package.json", "/etc/passwd",
                     "/static/", "/static/%00index.html", "/fields.py"):
            status, ctype, data = self.request("GET", path)
            self.assertIn(status, (400, 404), path)
            self.assertNotIn(b"import ", data, path)
            self.assertNotIn(b"root:", data, path)
            self.assertTrue(ctype.startswith("application/json"), path)
        self.assert_alive()

    def test_static_files_served(self):
        status, ctype, data = self.request("GET", "/")
        self.assertEqual(status, 200)
        self.assertTrue(ctype.startswith("text/html"))
        self.assertIn(b"/static/app.js", data)
        for path, kind in (("/static/app.js", "javascript"), ("/static/app.css", "text/css")):
            status, ctype, _ = self.request("GET", path)
            self.assertEqual(status, 200, path)
            self.assertIn(kind, ctype, path)
        # this server's node_modules does not exist: the chart library is a 404, not a crash
        status, _, _ = self.request("GET", "/vendor/uplot/uPlot.iife.min.js")
        self.assertEqual(status, 404)

    def test_methods(self):
        for method in ("PUT", "DELETE", "PATCH", "OPTIONS", "TRACE"):
            status, ctype, data = self.request(method, "/api/analyse", b"{}")
            self.assert_refused(status, ctype, data, 405, "not used")
        status, ctype, data = self.request("GET", "/api/analyse")
        self.assert_refused(status, ctype, data, 405, "takes POST")
        status, ctype, data = self.request("POST", "/static/app.js", b"{}")
        self.assert_refused(status, ctype, data, 404, "no API endpoint")
        self.assert_alive()

    def test_malformed_json(self):
        for body, pattern in ((b"{", "not JSON"), (b"\xff\xfe", "not JSON"), (b"[1, 2]", "JSON object"),
                              (b'{"document": NaN}', "not JSON"), (b"", "not JSON"),
                              (b"[" * 200000 + b"]" * 200000, "not JSON"),
                              (b'{"document": ' + b"[" * 200000 + b"]" * 200000 + b"}", "not JSON"),
                              (b'{"document": 1}', "'document': expected dict"),
                              (b'{"mode": "hybrid"}', "missing key 'document'")):
            status, ctype, data = self.request("POST", "/api/analyse", body, {"Content-Type": "application/json"})
            self.assert_refused(status, ctype, data, 400, pattern)
        self.assert_alive()

    def test_bad_content_length(self):
        for value in ("-1", "abc"):
            status, ctype, data = self.request("POST", "/api/analyse", None, {"Content-Length": value})
            self.assertEqual(status, 400, value)
        self.assert_alive()

    def test_malformed_requests(self):
        cases = [("/api/analyse", {"document": self.doc, "edit": {"field": "nope", "value": "1"}}, "unknown field"),
                 ("/api/analyse", {"document": self.doc, "edit": "mass=1"}, "'edit': expected"),
                 ("/api/open", {"name": "../../etc/passwd"}, "no built-in vehicle"),
                 ("/api/open", {"name": 3}, "'name': expected str"),
                 ("/api/cycle", {"document": self.doc, "cycle": "NOPE"}, "no built-in cycle"),
                 ("/api/cycle", {"document": self.doc, "cycle": "UDDS", "method": "sideways"}, "'method'"),
                 ("/api/dp", {"document": self.doc}, "missing key 'cycle'")]
        for path, body, pattern in cases:
            status, out = self.post(path, body)
            self.assertEqual(status, 400, (path, out))
            self.assertRegex(out["error"], pattern)
        self.assert_alive()

    def test_refused_documents_carry_the_library_message(self):
        bad = json.loads(json.dumps(self.doc))
        bad["vehicle"]["mass_kg"] = -5
        try:
            powertrain.Powertrain.from_json(bad)
        except powertrain.PowertrainError as e:
            library = e
        status, out = self.post("/api/analyse", {"document": bad})
        self.assertEqual(status, 422)
        self.assertEqual(out["error"], library.message)
        self.assertEqual(out["status"], library.status)
        self.assertEqual(out["pointer"], "/vehicle/mass_kg")
        for doc in ({}, {"type": "vehicle"}, {"type": "powertrain", "architecture": "warp"}):
            status, out = self.post("/api/analyse", {"document": doc})
            self.assertEqual(status, 422, doc)
            self.assertTrue(out["error"], doc)
        status, out = self.post("/api/analyse", {"document": self.doc, "edit": {"field": "mass", "value": "inf"}})
        self.assertEqual(status, 422)
        self.assertEqual(out["pointer"], "/vehicle/mass_kg")
        self.assertEqual(out["document"]["vehicle"]["mass_kg"], 1500)  # unchanged: the edit never applied
        self.assert_alive()

    def test_hostile_documents(self):
        # 400 random mutations of the document (a value replaced by another type or an extreme number,
        # a key dropped or added), 1 in 10 also run on a cycle: each is answered 200, 400 or 422 with
        # a message, never 500
        import random
        rng = random.Random(18)
        junk = [None, True, -1, 0, 1e308, -1e-308, "", "x" * 300, [], [1, "a"], {}, {"builtin": "nope"}, 2 ** 70]

        def paths(node, prefix=()):
            if isinstance(node, dict):
                for k, v in node.items():
                    yield prefix + (k,)
                    yield from paths(v, prefix + (k,))
            elif isinstance(node, list):
                for i, v in enumerate(node[:3]):
                    yield prefix + (i,)
                    yield from paths(v, prefix + (i,))
        where = list(paths(self.doc))
        seen = set()
        for _ in range(400):
            doc = json.loads(json.dumps(self.doc))
            path = rng.choice(where)
            parent = doc
            for p in path[:-1]:
                parent = parent[p]
            action = rng.random()
            if action < 0.7:
                parent[path[-1]] = rng.choice(junk)
            elif action < 0.85 and isinstance(parent, dict):
                del parent[path[-1]]
            elif isinstance(parent, dict):
                parent[str(path[-1]) + "_x"] = 1
            status, out = self.post("/api/analyse", {"document": doc, "mode": rng.choice(["electric", "hybrid", 3])})
            self.assertIn(status, (200, 400, 422), (path, out))
            if status != 200:
                self.assertTrue(out["error"], (path, out))
            seen.add(status)
            if rng.random() < 0.1:  # the drive-cycle endpoint on the same document
                status, out = self.post("/api/cycle", {"document": doc, "cycle": "UDDS",
                                                       "method": rng.choice(["backward", "forward"])})
                self.assertIn(status, (200, 400, 422), (path, "cycle", out))
        self.assertIn(422, seen)
        self.assert_alive()

    def test_non_finite_results_refused(self):
        # the library accepts a coupler ratio of 1e308 (json.md: "> 0") and its curves come back
        # infinite with PT_OK (a library finding); the server answers 422, naming where, and the
        # page never draws it. Once the library refuses the ratio, the answer is its message.
        doc = json.loads(json.dumps(self.doc))
        doc["coupler"]["ratio_2"] = 1e308
        status, out = self.post("/api/analyse", {"document": doc, "mode": "electric"})
        self.assertEqual(status, 422, out)
        self.assertRegex(out["error"], r"non-finite value at /curves/|^/coupler/ratio_2: ")

    def test_warnings_reach_the_page(self):
        doc = json.loads(json.dumps(self.doc))
        doc["vehicle"]["mass_kg"] = 1.7  # legal, implausible: t given as kg?
        status, out = self.post("/api/analyse", {"document": doc})
        self.assertEqual(status, 200)
        self.assertTrue(any(w.startswith("/vehicle/mass_kg") for w in out["warnings"]), out["warnings"])

    def test_many_at_once(self):
        # concurrent requests (a thread each) with their own handles: the same figures
        results = []

        def one():
            results.append(self.post("/api/analyse", {"document": self.doc, "mode": "hybrid"}))
        threads = [threading.Thread(target=one) for _ in range(6)]
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        tops = {r[1]["report"]["modes"][2]["top_speed_kmh"] for r in results}
        self.assertEqual([r[0] for r in results], [200] * 6)
        self.assertEqual(len(tops), 1)


class TestFigures(ServerCase):
    def test_report_is_the_library_report(self):
        status, out = self.post("/api/analyse", {"document": self.doc, "mode": "electric"})
        self.assertEqual(status, 200)
        with powertrain.Powertrain.from_file(HEV) as pt:
            self.assertEqual(out["report"], pt.performance())
            # the charts' curves are the library's (gear 1 tractive force, km/h on the axis)
            sp, f = pt.curve("electric", "tractive_force", 1, api.CURVE_POINTS)
        g, speeds, values = out["curves"]["tractive_force"][0]
        self.assertEqual(g, 1)
        self.assertEqual(values, list(f))
        self.assertEqual(speeds, [s * 3.6 for s in sp])
        self.assertEqual(out["mode"], "electric")

    def test_curves_are_what_they_are_labelled(self):
        # by hand from the page's own data, paper 000: D = (F_t - F_w) / (m g), F_w = rho Cd A v^2 / 2;
        # gradeability 100 tan(alpha) peaks at the report's maximum grade; road load f m g + F_w
        status, out = self.post("/api/analyse", {"document": self.doc, "mode": "electric"})
        self.assertEqual(status, 200)
        veh = self.doc["vehicle"]
        m, g = veh["mass_kg"], 9.80665
        half_rho_cda = 0.5 * veh["air_density_kg_m3"] * veh["drag_coefficient"] * veh["frontal_area_m2"]
        c = out["curves"]
        for (gear, v_kmh, force), (_, v2, dyn) in zip(c["tractive_force"], c["dynamic_factor"]):
            self.assertEqual(v_kmh, v2)
            for v, f, d in zip(v_kmh, force, dyn):
                self.assertAlmostEqual(d, (f - half_rho_cda * (v / 3.6) ** 2) / (m * g), delta=1e-9)
        _, v_rl, road = c["road_load"][0]
        for v, f in zip(v_rl, road):
            self.assertAlmostEqual(f, veh["rolling_resistance_coefficient"] * m * g + half_rho_cda * (v / 3.6) ** 2,
                                   delta=1e-6 * f)
        best = max(max(vals) for _, _, vals in c["grade_angle"])
        report = next(x for x in out["report"]["modes"] if x["mode"] == "electric")
        self.assertLessEqual(best, report["max_grade_pct"] * (1 + 1e-9))
        self.assertGreater(best, report["max_grade_pct"] * 0.995)  # 101 points against the library's search

    def test_adhesion(self):
        # the adhesion limit drawn with the force curves, by hand: phi x driven-axle share x m g on a level road
        status, out = self.post("/api/analyse", {"document": self.doc, "mode": "hybrid"})
        self.assertEqual(status, 200)
        self.assertFalse(out["ignore_adhesion"])
        veh = self.doc["vehicle"]
        limit = veh["adhesion_coefficient"] * veh["driven_axle_load_fraction"] * veh["mass_kg"] * 9.80665
        for f in out["curves"]["adhesion"][0][2]:
            self.assertAlmostEqual(f, limit, delta=1e-9 * limit)
        # the idealisation is an option, named in the answer: the report is the library's with the flag
        status, ideal = self.post("/api/analyse", {"document": self.doc, "mode": "hybrid", "ignore_adhesion": True})
        self.assertEqual(status, 200)
        self.assertTrue(ideal["ignore_adhesion"])
        with powertrain.Powertrain.from_file(HEV) as pt:
            self.assertEqual(ideal["report"], pt.performance(ignore_adhesion=True))
        hyb = ideal["report"]["modes"][2]
        self.assertEqual(hyb["max_grade_limit"], "none")  # 20 kN at the wheels holds any grade of 1500 kg
        self.assertTrue(all(v is None for v in ideal["curves"]["grade_angle"][0][2][:5]))
        self.assertLess(hyb["accel_0_100_s"], out["report"]["modes"][2]["accel_0_100_s"])
        status, bad = self.post("/api/analyse", {"document": self.doc, "ignore_adhesion": "yes"})
        self.assertEqual(status, 400)

    def test_edit_ratio_changes_top_speed_as_the_library(self):
        status, out = self.post("/api/analyse", {"document": self.doc, "mode": "hybrid",
                                                 "edit": {"field": "ratios", "value": "3.5, 1.6"}})
        self.assertEqual(status, 200)
        # a built-in gearbox becomes a merge patch, so the saved file is what the CLI reads
        self.assertEqual(out["document"]["gearbox"],
                         {"builtin": "gearbox_2speed_paper000", "efficiency": 0.92, "ratios": [3.5, 1.6]})
        with powertrain.Powertrain.from_json(out["document"]) as pt:
            self.assertEqual(out["report"]["modes"][2]["top_speed_kmh"], pt.top_speed("hybrid")["speed_kmh"])
        # by hand: bound by the engine's maximum speed (5700 rpm) in 2nd gear; the coupler's
        # output turns at w3 = w1 / S1 (paper 000), the wheels at w3 / (i2 i0): v = w3 r / (i2 i0)
        w_e = 5700 * 3.141592653589793 / 30
        v = w_e / 0.7125 * 0.32 / (1.6 * 4.1) * 3.6
        self.assertEqual(out["report"]["modes"][2]["top_speed_limit"], "engine_speed")
        self.assertAlmostEqual(out["report"]["modes"][2]["top_speed_kmh"], v, delta=0.05)

    def test_units_of_the_fields(self):
        status, out = self.post("/api/analyse", {"document": self.doc,
                                                 "edit": {"field": "motor_max", "value": "7000"}})
        self.assertEqual(status, 200)
        self.assertAlmostEqual(out["document"]["motor"]["max_speed_rad_s"], 7000 * 2 * 3.141592653589793 / 60,
                               places=9)
        by_id = {f["id"]: f["value"] for f in out["fields"]}
        self.assertEqual(by_id["motor_max"], 7000)
        self.assertEqual(by_id["motor_peak"], 120)  # kW
        self.assertEqual(by_id["battery_series"], 30)

    def test_cycle_backward_fuel_is_the_library_figure(self):
        status, out = self.post("/api/cycle", {"document": self.doc, "cycle": "UDDS", "method": "backward"})
        self.assertEqual(status, 200)
        with powertrain.BackwardSimulation.from_file(HEV) as b:
            s = b.run("UDDS")
        self.assertEqual(out["summary"]["fuel_g"], s["fuel_g"])
        # the cumulative fuel of the chart ends at the run's total (rate x step summed)
        self.assertAlmostEqual(out["series"]["fuel_g"][-1], s["fuel_g"], delta=1e-9 * s["fuel_g"])
        self.assertEqual(len(out["series"]["time_s"]), len(out["series"]["soc"]))


class TestCommand(unittest.TestCase):
    """python3 -m powertrain.web: a bad vehicle or port is a clear message and a non-zero exit."""

    def run_web(self, *args):
        import subprocess
        import sys
        return subprocess.run([sys.executable, "-m", "powertrain.web", *args], capture_output=True, text=True,
                              timeout=60)

    def test_local_only_by_default(self):
        srv = web.make_server(port=0)
        try:
            self.assertEqual(srv.server_address[0], "127.0.0.1")
        finally:
            srv.server_close()
        from powertrain.web.__main__ import main
        import inspect
        self.assertIn('default="127.0.0.1"', inspect.getsource(main))

    def test_bad_arguments(self):
        r = self.run_web("no-such-vehicle.json", "--port", "0")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("no-such-vehicle.json", r.stderr)
        self.assertIn("paper000_hev", r.stderr)  # the built-ins it could have named
        r = self.run_web("--port", "70000")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("--port: expected 0 to 65535", r.stderr)
        bad = os.path.join(HERE, "test_web_server.py")  # not JSON
        r = self.run_web(bad, "--port", "0")
        self.assertNotEqual(r.returncode, 0)
        self.assertIn("not JSON", r.stderr)


class TestFields(unittest.TestCase):
    def test_parse(self):
        f = fields.BY_ID["ratios"]
        self.assertEqual(fields.parse(f, "3.5, 1.8"), [3.5, 1.8])
        self.assertEqual(fields.parse(f, "3.5"), [3.5])
        for bad in ("", "a, b", "nan", "1e999"):
            with self.assertRaises(fields.FieldError):
                fields.parse(f, bad)
        with self.assertRaises(fields.FieldError):
            fields.parse(fields.BY_ID["battery_series"], "2.5")
        with self.assertRaises(fields.FieldError):
            fields.parse(fields.BY_ID["mass"], "1, 2")
        self.assertAlmostEqual(fields.parse(fields.BY_ID["motor_rated"], "70"), 70000.0)

    def test_apply_edit_keeps_the_original(self):
        doc = {"gearbox": "gearbox_2speed_paper000"}
        out = fields.apply_edit(doc, "final_drive", "4.3")
        self.assertEqual(out, {"gearbox": {"builtin": "gearbox_2speed_paper000", "final_drive_ratio": 4.3}})
        self.assertEqual(doc, {"gearbox": "gearbox_2speed_paper000"})


if __name__ == "__main__":
    unittest.main()
