"""bench_dp's hybrid (tests/benchmarks/dp_ref_model.h, ported line by line)
through the Python binding: a vectorised numpy model, and without numpy a
per-pair loop, each called as DPM calls its model (pt_dp_set_model's
layout). Prints ms per solve, best of REPS, and the fuel, to set beside
bench_dp's per-pair and fast C routes.

    PT_LIBRARY=build/lib/libpowertrain.so PYTHONPATH=bindings/python \\
        python3 tests/benchmarks/bench_dp_python.py [REPS] [STATES...]
"""
import math
import sys
import time

import powertrain
from powertrain._arrays import HAVE_NUMPY

if HAVE_NUMPY:
    import numpy as np

N, NU = 661, 21


def tables():
    """p_b, fuel per (stage, split): dp_ref_model.h's ref_build."""
    v = list(powertrain.Cycle.builtin("UDDS").column("speed_m_s"))
    u = [-1.0 + 2.0 * j / (NU - 1) for j in range(NU)]
    m, g, cr, rho_cda, rw = 1500.0, 9.81, 0.012, 1.2 * 0.3 * 2.2, 0.31
    ratios, fd, eta_g = [3.5, 2.1, 1.4, 1.0, 0.8], 4.0, 0.95
    eta_m, tm_max, pm_max, p_aux, e_w, lhv = 0.9, 200.0, 30e3, 300.0, 0.4, 42.7e3
    pb, fu = [[math.nan] * NU for _ in range(N)], [[math.nan] * NU for _ in range(N)]
    for k in range(N):
        v0, v1 = v[k], v[k + 1]
        vm, a = 0.5 * (v0 + v1), (v1 - v0) / 1.0
        f = m * a + (m * g * cr if vm > 0 else 0.0) + 0.5 * rho_cda * vm * vm
        ww, tw = vm / rw, f * rw
        gear = 0
        for i in range(4, -1, -1):
            if ww * ratios[i] * fd >= 105.0:
                gear = i
                break
        ig = ratios[gear] * fd
        w = ww * ig
        t = tw / (ig * eta_g) if tw > 0 else tw * eta_g / ig
        te_max = 90.0 + 70.0 * (w / 300.0) - 35.0 * (w / 300.0) * (w / 300.0)
        tm_lim = min(tm_max, pm_max / w) if w > 0 else tm_max
        for j in range(NU):
            tm = u[j] * t
            te = t - tm
            ok = abs(tm) <= tm_lim and w <= 600.0
            if t < 0 and u[j] < 0:
                ok = False
            if te > 0:
                ok = ok and te <= te_max
            if ok:
                pm = w * tm
                pb[k][j] = (pm / eta_m if pm > 0 else pm * eta_m) + p_aux
                fu[k][j] = (w * te + 0.004 * w * w * w / 300.0 + 600.0) / e_w / lhv * 1.0 if te > 0 else 0.0
    return u, pb, fu


U, PB, FU = tables()
DTQ, I_MAX = 1.0 / (6.5 * 3600.0), 150.0
if HAVE_NUMPY:
    PBA, FUA = np.array(PB), np.array(FU)


def model_numpy(k, x, u):
    j = np.rint((u[:, 0] + 1.0) * 0.5 * (NU - 1)).astype(np.intp)
    p = PBA[k, j]
    voc = 300.0 + 40.0 * x
    r = 0.12 + 0.06 * (1.0 - x)
    with np.errstate(invalid="ignore"):
        disc = voc * voc - 4.0 * r * p
        cur = (voc - np.sqrt(disc)) * (1.0 / (2.0 * r))
        xn = x - cur * DTQ
        bad = ~(disc >= 0) | ~(np.abs(cur) <= I_MAX)
    return xn, FUA[k, j], bad.astype(np.int32)


def model_lists(k, x, u):
    xn, c, inf = [0.0] * len(x), [0.0] * len(x), [0] * len(x)
    col = u.column(0)
    for i in range(len(x)):
        j = int(round((col[i] + 1.0) * 0.5 * (NU - 1)))
        p, s = PB[k][j], x[i]
        voc, r = 300.0 + 40.0 * s, 0.12 + 0.06 * (1.0 - s)
        disc = voc * voc - 4.0 * r * p
        if not disc >= 0:
            inf[i] = 1
            continue
        cur = (voc - math.sqrt(disc)) * (1.0 / (2.0 * r))
        if not abs(cur) <= I_MAX:
            inf[i] = 1
            continue
        xn[i], c[i] = s - cur * DTQ, FU[k][j]
    return xn, c, inf


def main():
    reps = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    grids = [int(a) for a in sys.argv[2:]] or [61, 1201]
    model = model_numpy if HAVE_NUMPY else model_lists
    for nx in grids:
        with powertrain.DP(N, [[u] for u in U]) as dp:
            dp.set(state_points=nx, state_min=0.4, state_max=0.8, state_initial=0.6, final_min=0.59,
                   final_max=0.61)
            best, r = math.inf, None
            for _ in range(reps):
                t0 = time.perf_counter()
                r = dp.solve(model)
                best = min(best, time.perf_counter() - t0)
            print("python %s model, %4d SOC x %d splits x %d stages: %8.2f ms  fuel %.6f g"
                  % ("numpy" if HAVE_NUMPY else "per-pair", nx, NU, N, best * 1e3, r["cost"]))


if __name__ == "__main__":
    main()
