"""powertrain.plot writes the charts (skipped with a message without matplotlib)."""
import os
import tempfile
import unittest

import powertrain
import powertrain.plot as pp


@unittest.skipUnless(pp.HAVE_MATPLOTLIB, "matplotlib (Debian's python3-matplotlib) is not installed for this interpreter")
class TestPlot(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp()

    def written(self, ax, name):
        path = os.path.join(self.dir, name)
        pp.save(ax, path)
        self.assertGreater(os.path.getsize(path), 2000)
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), b"\x89PNG\r\n\x1a\n")

    def test_traction(self):
        v = [5 * i for i in range(40)]
        self.written(pp.traction(v, [[4000 - 10 * x for x in v], [2000 - 4 * x for x in v]], [200 + 0.3 * x * x for x in v]),
                     "traction.png")

    def test_cycle_with_modes(self):
        t = list(range(100))
        speed = [min(50, i) for i in t]
        modes = [0] * 10 + [2] * 30 + [3] * 30 + [5] * 20 + [0] * 10
        soc = [0.6 - 0.001 * i for i in t]
        self.written(pp.cycle(t, speed, soc, modes), "cycle.png")

    def test_operating_points(self):
        e = powertrain.Engine.builtin("engine_ci60_mercedes_1p7l")
        self.written(pp.operating_points(e, [200, 250, 300], [50, 80, 120]), "engine.png")

    def test_hf_and_sensitivity(self):
        self.written(pp.fuel_vs_hf([0.2, 0.3, 0.4, 0.5], [10, 9.5, 9.2, 9.4], optimum=0.4), "hf.png")
        self.written(pp.sensitivity(["displacement", "bore/stroke"], [1.9, -1.5]), "sens.png")


if __name__ == "__main__":
    unittest.main()
