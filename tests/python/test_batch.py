"""Batch runs from Python (powertrain.batch) and the CLI (powertrain batch):
rows equal to single BackwardSimulation runs, a refused vehicle in its rows,
1 and 2 threads alike, progress and cancelling, the CSV/JSON tables, the
distributed route through powertrain.sweep.run (processes; Dask when
installed), and the command-line tool's table."""
import csv
import io
import json
import os
import subprocess
import unittest

import powertrain
import powertrain.batch as batch
from powertrain import BackwardSimulation

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
DATA = os.path.join(ROOT, "tests", "data", "powertrains")
VEHICLES = [os.path.join(DATA, "p2_simple.json"), "paper002_hetv", os.path.join(DATA, "bev_simple.json"),
            os.path.join(DATA, "conventional_simple.json")]
CYCLES = ["UDDS", "HWFET"]


class TestBatch(unittest.TestCase):
    def test_rows_equal_single_runs(self):
        rows = batch.run(VEHICLES, CYCLES, threads=2)
        self.assertEqual(len(rows), len(VEHICLES) * len(CYCLES))
        for r in rows:
            self.assertEqual(r["vehicle"], VEHICLES[r["vehicle_index"]])
            self.assertEqual(r["cycle"], CYCLES[r["cycle_index"]])
            if r["vehicle"] == "paper002_hetv":  # the planetary: its energy management is the DP
                self.assertEqual(r["status"], "PT_E_UNSUPPORTED")
                self.assertTrue(r["message"].startswith("paper002_hetv on %s: pt_backward_new: " % r["cycle"]))
                self.assertIsNone(r["fuel_g"])
                continue
            self.assertEqual((r["status"], r["message"]), ("PT_OK", ""))
            p = r["vehicle"]
            with BackwardSimulation.from_file(p) as sim:
                s = sim.run(r["cycle"])
            self.assertEqual(r["fuel_g"], s["fuel_g"])  # the same bits
            self.assertEqual(r["soc_final"], s["soc_final"])
            self.assertEqual(r["misses"], s["misses"]["count"])
            self.assertEqual(r["distance_m"], s["distance_m"])
            self.assertEqual(r["electric_kwh"], s["electric_kwh_per_100km"] * s["distance_m"] / 1e5)
        self.assertGreater(rows[0]["fuel_g"], 100.0)  # the p2 on UDDS burns fuel

    def test_threads_alike_progress_cancel(self):
        with batch.Batch(VEHICLES, CYCLES) as b:
            seen = []
            one = b.run(1, progress=lambda done, total: seen.append((done, total)))
            self.assertEqual(seen[-1], (8, 8))
            self.assertEqual(seen, sorted(seen))
            self.assertEqual(b.run(2), one)
            self.assertEqual(b.run(0), one)
            with self.assertRaises(powertrain.CancelledError):
                b.run(1, progress=lambda done, total: True)
            self.assertEqual(b.rows()[-1]["status"], "PT_E_CANCELLED")
            with self.assertRaises(ZeroDivisionError):  # an exception in the callback cancels and is re-raised
                b.run(2, progress=lambda done, total: 1 / 0)
            b.run(2)
            table = list(csv.DictReader(io.StringIO(b.to_csv())))
            self.assertEqual(len(table), 8)
            self.assertEqual(float(table[0]["fuel_g"]), one[0]["fuel_g"])
            self.assertEqual(table[2]["status"], "PT_E_UNSUPPORTED")
            js = b.to_json()["runs"]
            self.assertEqual(js[0]["fuel_g"], one[0]["fuel_g"])
            self.assertIsNone(js[2]["fuel_g"])
        with self.assertRaises(powertrain.RangeError):
            batch.run(VEHICLES[:1], CYCLES, threads=65)

    def test_frame(self):
        rows = batch.run(VEHICLES[2:3], ["UDDS"])
        frame = batch.to_frame(rows)
        try:
            import pandas  # noqa: F401
            self.assertEqual(list(frame["fuel_g"]), [rows[0]["fuel_g"]])
        except ImportError:
            self.assertIs(frame, rows)

    def test_distributed(self):
        """The sweeps' executor route: blocks of vehicles, each a C batch in a worker process."""
        with open(VEHICLES[0]) as f:
            texts = [f.read(), VEHICLES[2], VEHICLES[3]]
        here = batch.run(texts, CYCLES, threads=1)
        there = batch.run_distributed(texts, CYCLES, block=2)
        self.assertEqual([r["fuel_g"] for r in there], [r["fuel_g"] for r in here])
        self.assertEqual([r["vehicle_index"] for r in there], [r["vehicle_index"] for r in here])
        try:
            import dask.distributed
        except ImportError:
            return
        with dask.distributed.Client(processes=False, n_workers=1, threads_per_worker=2) as client:
            dsk = batch.run_distributed(texts, CYCLES, executor=client, block=1)
        self.assertEqual([r["fuel_g"] for r in dsk], [r["fuel_g"] for r in here])


@unittest.skipUnless(os.environ.get("PT_CLI"), "PT_CLI (the powertrain tool) not set")
class TestCli(unittest.TestCase):
    def run_cli(self, *args):
        return subprocess.run([os.environ["PT_CLI"], *args], capture_output=True, text=True, timeout=60)

    def test_table_csv_json(self):
        r = self.run_cli("batch", VEHICLES[0], "paper002_hetv", "--cycle", "UDDS", "--cycle", "HWFET", "--threads", "2")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("2 vehicles x 2 cycles = 4 runs", r.stdout)
        self.assertIn("paper002_hetv on UDDS: pt_backward_new:", r.stdout)
        self.assertIn("2 of 4 runs failed", r.stdout)
        r = self.run_cli("batch", VEHICLES[0], "--cycle", "UDDS", "--csv", "-")
        row = list(csv.DictReader(io.StringIO(r.stdout)))[0]
        with BackwardSimulation.from_file(VEHICLES[0]) as sim:
            fuel = sim.run("UDDS")["fuel_g"]
        self.assertEqual(float(row["fuel_g"]), fuel)
        j = json.loads(self.run_cli("--json", "batch", VEHICLES[0], "--cycle", "UDDS").stdout)
        self.assertTrue(j["ok"])
        self.assertEqual(j["command"], "batch")
        self.assertEqual(j["input"], {"vehicles": [VEHICLES[0]], "cycles": ["UDDS"], "threads": 0})
        self.assertEqual(j["result"]["runs"][0]["fuel_g"], fuel)

    def test_usage_errors(self):
        self.assertEqual(self.run_cli("batch", VEHICLES[0]).returncode, 2)  # no cycle
        r = self.run_cli("batch", VEHICLES[0], "--cycle", "UDDS", "--threads", "x")
        self.assertEqual(r.returncode, 2)
        self.assertIn("--threads: expected an integer in [0, 64]", r.stderr)
        r = self.run_cli("batch", "no_such_vehicle", "--cycle", "UDDS")
        self.assertEqual(r.returncode, 1)
        self.assertEqual(self.run_cli("batch", "--help").returncode, 0)


if __name__ == "__main__":
    unittest.main()
