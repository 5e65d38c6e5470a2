"""docs/reliability.md "Limits": an accepted input costs at most
32 MiB + 512 x its size in memory and never more than 1.1 GiB; an input
beyond a limit is refused cheaply. Each case is an input at the edge of a
limit, run through the command-line tool in a process of its own, its peak
resident memory (getrusage of that child) checked against the bound (issue 20
item 10)."""
import os
import resource
import subprocess
import sys
import tempfile
import unittest

CLI = os.environ["PT_CLI"]
MIB = 1024 * 1024
CEILING = 1.1 * 1024 * MIB
VALUES_MAX = 4 * MIB  # 4 Mi JSON values, docs/json.md


def run_measured(*args):
    """(exit code, stderr, peak RSS in bytes) of one run of the tool."""
    code = ("import resource, subprocess, sys\n"
            "r = subprocess.run(sys.argv[1:], capture_output=True, text=True)\n"
            "sys.stdout.write('%d %d\\n' % (r.returncode, resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss))\n"
            "sys.stdout.write(r.stderr)\n")
    out = subprocess.run([sys.executable, "-c", code, CLI] + list(args), capture_output=True, text=True).stdout
    head, _, err = out.partition("\n")
    rc, kib = head.split()
    return int(rc), err, int(kib) * 1024


def bound(size):
    return min(32 * MIB + 512 * size, CEILING)


class TestMemoryAtTheLimits(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def accepted(self, path, *args):
        rc, err, peak = run_measured(*args)
        self.assertEqual(rc, 0, err)
        size = os.path.getsize(path)
        self.assertLessEqual(peak, bound(size), "%s: %.0f MB for %.1f MB of input" % (args[0], peak / 1e6, size / 1e6))
        return peak

    def test_values_at_the_cap_in_a_note(self):
        n = VALUES_MAX - 16  # the document's other values fit under the cap
        path = self.write("zeros.json", '{"type": "table1d", "x": [0, 1], "y": [0, 1], "description_note": ['
                          + ",".join(["0"] * n) + "]}")
        self.accepted(path, "check", path)

    def test_table_of_2_mi_points(self):
        n = 2 * MIB - 8
        xs = ",".join(str(i) for i in range(n))
        path = self.write("table.json", '{"type": "table1d", "x": [%s], "y": [%s]}' % (xs, xs))
        self.accepted(path, "check", path)

    def test_csv_cycle_of_4_mi_rows_through_a_backward_run(self):
        rows = 4 * MIB - 1
        path = self.write("big.csv", "time_s,speed_m_s\n" + "".join("%d,%d\n" % (i, (i // 10) % 20) for i in range(rows)))
        self.accepted(path, "cycle", "paper000_ev", "--cycle", path)

    def test_resampled_to_the_bound(self):
        path = self.write("slow.csv", "time_s,speed_m_s\n0,0\n99999,1\n")  # resampled to 100 000 samples at 1 s
        self.accepted(path, "cycle", "paper000_ev", "--cycle", path)

    def test_beyond_the_limits_refused_cheaply(self):
        many = self.write("objects.json", '{"type": "table1d", "x": [0, 1], "y": [0, 1], "n_note": ['
                          + ",".join(["{}"] * (VALUES_MAX + 1)) + "]}")
        rc, err, peak = run_measured("check", many)
        self.assertEqual(rc, 1)
        self.assertIn("values", err)
        self.assertLess(peak, 32 * MIB + 2 * os.path.getsize(many))  # counted before parsing: no tree built
        tiny = self.write("expand.csv", "time_s,speed_m_s\n0,0\n3550000,1\n")
        rc, err, peak = run_measured("cycle", "paper000_ev", "--cycle", tiny)
        self.assertEqual(rc, 1)
        self.assertIn("samples", err)
        self.assertLess(peak, 32 * MIB)


if __name__ == "__main__":
    unittest.main()
