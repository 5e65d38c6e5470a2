"""DP through a Python model: the same optimum as brute force, errors raised."""
import itertools
import math
import unittest

import powertrain

DX = 0.05
CONTROLS = [[-2 * DX], [-DX], [0.0], [DX], [2 * DX]]


def step(k, x, u):
    return x + u, (1.0 + k) * u * u + 0.3 * (x - 0.4) ** 2 + 0.05 * math.cos(7.0 * x * u)


def model(stage, xs, us):
    out = [step(stage, x, u[0]) for x, u in zip(xs, us)]
    return [o[0] for o in out], [o[1] for o in out], [0] * len(xs)


class TestDP(unittest.TestCase):
    def test_brute_force(self):
        n = 5
        best = math.inf
        for seq in itertools.product([c[0] for c in CONTROLS], repeat=n):
            x, cost, ok = 0.2, 0.0, True
            for k, u in enumerate(seq):
                x, c = step(k, x, u)
                cost += c
                ok = ok and -1e-12 <= x <= 1 + 1e-12
            if ok and 0.6 - 1e-12 <= x <= 0.7 + 1e-12:
                best = min(best, cost)
        with powertrain.DP(n, CONTROLS) as dp:
            dp.set(state_points=21, state_initial=0.2, final_min=0.6, final_max=0.7)
            r = dp.solve(model)
            self.assertAlmostEqual(r["cost"], best, places=12)
            self.assertAlmostEqual(r["backward_cost"], best, places=12)
            self.assertEqual(len(r["state"]), n + 1)
            self.assertGreater(r["memory_bytes"], 0)
            self.assertEqual(dp.get("state_points"), 21)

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

    def test_bad_param(self):
        dp = powertrain.DP(3, CONTROLS)
        with self.assertRaises(powertrain.RangeError):
            dp.set(state_points=1)


if __name__ == "__main__":
    unittest.main()
