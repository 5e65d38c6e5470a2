"""DP through a Python model: the same optimum as brute force, errors raised."""
import itertools
import math
import unittest

import powertrain
from powertrain._arrays import HAVE_NUMPY

DX = 0.05
CONTROLS = [[-2 * DX], [-DX], [0.0], [DX], [2 * DX]]


def step(k, x, u):
    return x + u, (1.0 + k) * u * u + 0.3 * (x - 0.4) ** 2 + 0.05 * math.cos(7.0 * x * u)


def model(stage, xs, us):
    out = [step(stage, x, u[0]) for x, u in zip(xs, us)]
    return [o[0] for o in out], [o[1] for o in out], [0] * len(xs)


def brute_force(controls, n, lo, hi):
    """The least cost over every sequence of n controls from 0.2 that stays
    in [0, 1] and ends in [lo, hi]."""
    best = math.inf
    for seq in itertools.product(controls, repeat=n):
        x, cost, ok = 0.2, 0.0, True
        for k, u in enumerate(seq):
            x, c = step(k, x, u)
            cost += c
            ok = ok and -1e-12 <= x <= 1 + 1e-12
        if ok and lo - 1e-12 <= x <= hi + 1e-12:
            best = min(best, cost)
    return best


class TestDP(unittest.TestCase):
    def test_brute_force(self):
        n = 5
        best = brute_force([c[0] for c in CONTROLS], n, 0.6, 0.7)
        with powertrain.DP(n, CONTROLS) as dp:
            dp.set(state_points=21, state_initial=0.2, final_min=0.6, final_max=0.7)
            r = dp.solve(model)
            self.assertAlmostEqual(r["cost"], best, places=12)
            self.assertAlmostEqual(r["backward_cost"], best, places=12)
            self.assertEqual(len(r["state"]), n + 1)
            self.assertGreater(r["memory_bytes"], 0)
            self.assertEqual(dp.get("state_points"), 21)

    def test_lines_grid(self):
        # controls off the grid: on grid="lines" (nodes re-spread between the
        # boundary lines per stage) 21 nodes find the brute-force optimum,
        # the fixed grid's are above it; a real sequence is never below
        ctl = [-0.083, -0.037, 0.0, 0.041, 0.09]
        n = 6
        best = brute_force(ctl, n, 0.45, 0.55)
        got = {}
        for grid in ("fixed", "lines"):
            with powertrain.DP(n, [[u] for u in ctl]) as dp:
                dp.set(state_points=21, state_initial=0.2, final_min=0.45, final_max=0.55, grid=grid)
                r = dp.solve(model)
                self.assertGreaterEqual(r["cost"], best - 1e-12)
                self.assertTrue(0.45 - 1e-12 <= r["state"][-1] <= 0.55 + 1e-12)
                got[grid] = r["cost"]
        self.assertAlmostEqual(got["lines"], best, places=12)
        self.assertGreater(got["fixed"], best + 1e-4)
        with powertrain.DP(n, [[u] for u in ctl]) as dp:
            dp.set(grid="lines", infeasible_handling="penalty")
            with self.assertRaises(powertrain.PowertrainError) as e:
                dp.solve(model)
            self.assertIn("PT_DP_GRID_LINES follows the boundary lines", str(e.exception))

    def test_brute_force_with_modes(self):
        # three modes: control j leads to mode j % 3; moving up costs 0.02 a mode
        n, modes = 4, 3
        mode = [j % modes for j in range(len(CONTROLS))]
        move = [[0.02 * (e - d) if e > d else 0.0 for e in range(modes)] for d in range(modes)]
        best = math.inf
        for seq in itertools.product(range(len(CONTROLS)), repeat=n):
            x, d, cost, ok = 0.2, 0, 0.0, True
            for k, j in enumerate(seq):
                x, c = step(k, x, CONTROLS[j][0])
                cost += c + move[d][mode[j]]
                d = mode[j]
                ok = ok and -1e-12 <= x <= 1 + 1e-12
            if ok and 0.6 - 1e-12 <= x <= 0.7 + 1e-12:
                best = min(best, cost)
        with powertrain.DP(n, CONTROLS) as dp:
            dp.set(state_points=21, state_initial=0.2, final_min=0.6, final_max=0.7, mode_initial=0)
            dp.set_modes(mode, move)
            r = dp.solve(model)
            self.assertAlmostEqual(r["cost"], best, places=12)
            self.assertEqual(r["mode"][0], 0)
            self.assertEqual(r["mode"][1:], [mode[j] for j in r["control"]])
            self.assertEqual(dp.cost_to_go(0, 0.2, mode=0), r["backward_cost"])
            self.assertLessEqual(dp.cost_to_go(0, 0.2), r["backward_cost"])
            with self.assertRaises(powertrain.RangeError):
                dp.set_modes(mode, [[0.0, -1.0, 0.0]] * 3)

    def test_infeasible(self):
        dp = powertrain.DP(3, CONTROLS)
        dp.set(state_initial=0.0, final_min=0.9, final_max=1.0)
        with self.assertRaises(powertrain.InfeasibleError) as cm:
            dp.solve(model)
        self.assertIn("final window cannot be reached", cm.exception.message)
        self.assertEqual(dp.infeasibility(), (0, 0))

    def test_model_exception_propagates(self):
        def bad(stage, xs, us):
            raise ZeroDivisionError("model bug")
        dp = powertrain.DP(3, CONTROLS)
        with self.assertRaises(ZeroDivisionError):
            dp.solve(bad)

    def test_arrays_passed(self):
        # zero-copy read-only numpy views with numpy, memoryviews without
        seen = []

        def probe(stage, xs, us):
            seen.append((type(xs), len(xs), len(us)))
            if HAVE_NUMPY:
                import numpy as np
                self.assertIsInstance(xs, np.ndarray)
                self.assertIsNotNone(xs.base)  # a view, not a copy
                self.assertFalse(xs.flags.writeable)
                self.assertEqual(us.shape, (len(xs), 1))
                col = us[:, 0]
            else:
                self.assertIsInstance(xs, memoryview)
                self.assertEqual(xs.format, "d")
                self.assertIsInstance(us, powertrain.dp.ControlView)
                col = us.column(0)
                self.assertEqual(us[0], (col[0],))
            return model(stage, xs, [[v] for v in col])
        with powertrain.DP(4, CONTROLS) as dp:
            dp.set(state_points=21, state_initial=0.2, final_min=0.6, final_max=0.7)
            r = dp.solve(probe)
            ref = dp.solve(model)
            self.assertEqual(r["cost"], ref["cost"])
        # the backward pass's first call: every node and control, then one state at a time
        self.assertEqual(seen[0][1:], (21 * 5, 21 * 5))
        self.assertIn(5, [s[1] for s in seen])

    def test_wrong_returns(self):
        n = 21 * 5  # the first call: stage 3, every node and control

        def short(stage, xs, us):
            xn, c, inf = model(stage, xs, us)
            return xn, c[:-1], inf
        cases = [(short, ValueError, "DP model at stage 3: cost has %d values, expected %d (one per (state, control) "
                  "pair)" % (n - 1, n)),
                 (lambda k, x, u: None, TypeError, "DP model at stage 3: expected (x_next, cost, infeasible), each of "
                  "%d values, got NoneType" % n),
                 (lambda k, x, u: (model(k, x, u)[0], 7.0, [0] * len(x)), TypeError,
                  "DP model at stage 3: cost must be a sequence of %d numbers (one per (state, control) pair), got "
                  "float" % n),
                 (lambda k, x, u: (["a"] * len(x), [0.0] * len(x), [0] * len(x)), TypeError,
                  "DP model at stage 3: x_next must hold %d numbers" % n)]
        for fn, exc, msg in cases:
            with powertrain.DP(4, CONTROLS) as dp:
                dp.set(state_points=21, state_initial=0.2, final_min=0.6, final_max=0.7)
                with self.assertRaises(exc) as cm:
                    dp.solve(fn)
                self.assertTrue(str(cm.exception).startswith(msg), str(cm.exception))

    def test_policy_forward_boundary(self):
        n = 4
        with powertrain.DP(n, CONTROLS) as dp:
            dp.set(state_points=21, state_initial=0.2, final_min=0.6, final_max=0.7)
            r = dp.solve(model)
            j, e, v = dp.policy(0, 0.2)
            self.assertEqual(j, r["control"][0])
            self.assertEqual(e, 0)
            self.assertAlmostEqual(v, r["backward_cost"], places=12)  # 0.2 is a node
            f = dp.forward_from(0.3)
            self.assertEqual(len(f["state"]), n + 1)
            self.assertTrue(0.6 - 1e-12 <= f["state"][-1] <= 0.7 + 1e-12)
            self.assertAlmostEqual(f["cost"], dp.cost_to_go(0, 0.3), places=12)  # grid-aligned: exact
            self.assertEqual(dp.result()["cost"], r["cost"])  # the solve's own trajectory is kept
            b = dp.boundary()
            self.assertEqual(b["low_cost"][n], 0.0)
            self.assertAlmostEqual(b["low"][0], 0.2, places=9)  # 4 steps of at most 0.1 up to 0.6
            self.assertAlmostEqual(b["low_cost"][0], dp.cost_to_go(0, b["low"][0]), places=12)
            self.assertEqual(dp.workers_used(), 1)
            with self.assertRaises(powertrain.InfeasibleError):
                dp.forward_from(0.1)

    def test_bad_param(self):
        dp = powertrain.DP(3, CONTROLS)
        with self.assertRaises(powertrain.RangeError):
            dp.set(state_points=1)


if __name__ == "__main__":
    unittest.main()
