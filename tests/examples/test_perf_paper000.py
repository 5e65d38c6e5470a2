"""examples/perf_paper000: paper 000's workflow on its Table 1 vehicle."""
import os
import re
import subprocess
import unittest

EXE = os.environ["PT_PERF_PAPER000"]
VEHICLES = os.environ["PT_VEHICLES"]


class TestPerfPaper000(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.r = subprocess.run([EXE, VEHICLES], capture_output=True, text=True)

    def test_exit_status(self):
        self.assertEqual(self.r.returncode, 0, self.r.stdout + self.r.stderr)
        self.assertIn("hand checks: ok", self.r.stdout)

    def row(self, label):
        line = next(l for l in self.r.stdout.splitlines() if l.startswith(label))
        return [float(x) for x in re.findall(r"-?\d+\.\d+", line)]

    def test_table2_rows(self):
        top = self.row("Maximum speed (km/h)")
        # ours | paper for each mode; the paper's column is printed as given
        self.assertEqual(top[1::2], [180.87, 198.80, 198.00])
        self.assertAlmostEqual(top[0], 130.77, places=2)  # 8000 rpm in 2nd gear
        self.assertAlmostEqual(top[4], 130.77, places=2)  # the coupled motor holds the HEV too
        grade = self.row("Maximum grade (%)")
        self.assertAlmostEqual(grade[0], 46.50, places=2)  # adhesion: 0.8 x 0.6 - 0.015
        t = self.row("0-100 km/h time (s)")
        self.assertLess(t[4], t[0])  # hybrid faster than electric
        self.assertLess(t[4], t[2])  # and than engine only

    def test_matching_lines(self):
        self.assertRegex(self.r.stdout, r"i1 = 3\.50, bounds \[0\.988, 1\.568\] \(grade, adhesion\)")
        self.assertRegex(self.r.stdout, r"P1 = 29\.4 kW")

    def test_bad_directory(self):
        r = subprocess.run([EXE, "/nonexistent"], capture_output=True, text=True)
        self.assertEqual(r.returncode, 1)
        self.assertIn("paper000_ev.json", r.stderr)


if __name__ == "__main__":
    unittest.main()
