"""Sweeps on executors: processes, threads, in-process, and a Dask cluster
(skipped with a message when Dask is not installed) give identical results."""
import concurrent.futures
import os
import unittest

import powertrain.sweep as sweep

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, "..", "data", "powertrains")


def tasks():
    out = []
    for name in ("p2_simple.json", "bev_simple.json", "series_simple.json"):
        with open(os.path.join(DATA, name)) as f:
            text = f.read()
        points = [[0.5 * i, 0.2 * (i % 5) - 0.4, 0.01 * (i % 3), 1, 0.1 * (i % 7)] for i in range(40)]
        out.append({"kind": "operating_points", "powertrain": text, "points": points})
    return out


class TestSweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.reference = sweep.run(tasks(), executor=sweep.sequential())

    def test_reference_is_physical(self):
        self.assertEqual(len(self.reference), 3)
        for result in self.reference:
            self.assertEqual(len(result), 40)
            self.assertTrue(all(fuel >= 0.0 for fuel, _, _ in result))

    def test_processes(self):
        self.assertEqual(sweep.run(tasks(), max_workers=2), self.reference)

    def test_threads(self):
        with concurrent.futures.ThreadPoolExecutor(2) as ex:
            self.assertEqual(sweep.run(tasks(), executor=ex), self.reference)

    def test_error_names_the_task(self):
        bad = tasks() + [{"kind": "nonsense"}]
        with self.assertRaises(ValueError) as cm:
            sweep.run(bad, executor=sweep.sequential())
        self.assertIn("task 3", str(cm.exception))

    def test_dask_cluster(self):
        try:
            from dask.distributed import Client, LocalCluster
        except ImportError:
            self.skipTest("Dask (Debian's python3-distributed) is not installed for this interpreter")
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
                Client(cluster) as client:
            self.assertEqual(sweep.run(tasks(), executor=client), self.reference)


if __name__ == "__main__":
    unittest.main()
