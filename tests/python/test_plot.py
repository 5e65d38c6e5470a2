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

    def test_traction_per_gear_axes(self):
        """Each gear over its own speed range (issue 19 item 11): gear 1 ends at its own limit."""
        p = powertrain.Powertrain.builtin("paper000_ev")
        ax = pp.traction_of(p, "electric", points=41)
        lines = ax.get_lines()
        c1 = p.curve("electric", "tractive_force", gear=1, points=41)
        self.assertAlmostEqual(max(lines[0].get_xdata()), 3.6 * max(c1.speed_m_s), delta=1e-9)
        self.assertLess(max(lines[0].get_xdata()), max(lines[1].get_xdata()))  # not stretched to gear 2's
        self.assertEqual(list(lines[0].get_ydata()), list(c1.value))
        self.written(ax, "traction_of.png")
        with self.assertRaises(ValueError):
            pp.traction([[0, 10], [0, 10, 20]], [[1, 2], [1, 2]], [0, 1, 2])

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
