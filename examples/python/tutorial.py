#!/usr/bin/env python3
"""A researcher's first hour with libpowertrain from Python, step by step.

    PYTHONPATH=bindings/python python3 examples/python/tutorial.py [--plots DIR]

Each step prints what it found; the run is also a test (tests/examples:
`tutorial`), so every call shown here works as written. Standard library
only; numpy, pandas and matplotlib are used when present.
"""
import argparse
import json
import os
import sys

import powertrain

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..")


def step(title):
    print("\n== " + title)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--plots", help="write the charts (PNG) into this folder (needs matplotlib)")
    args = ap.parse_args()

    step("1. What is built in")
    vehicles = [e["name"] for e in powertrain.builtins() if e["kind"] == "powertrain"]
    print("vehicles:", ", ".join(vehicles))
    print("cycles:  ", ", ".join(e["name"] for e in powertrain.builtins() if e["kind"] == "cycle"))

    step("2. A vehicle: a built-in, a file or a document (one rule: Powertrain.open)")
    doc = json.loads(powertrain.builtin_text("paper000_hev"))   # a built-in's document, to edit
    doc["vehicle"]["mass_kg"] += 100.0                          # 100 kg of payload
    heavy = powertrain.Powertrain.open(doc)
    base = powertrain.Powertrain.open("paper000_hev")
    print(base.info())

    step("3. Performance (paper 000): top speed, gradeability, 0-100 km/h")
    for mode in base.info()["modes"]:
        t, g, a = base.top_speed(mode), base.max_grade(mode), base.accel_time(mode)
        print("%-8s top %.1f km/h (%s), grade %.1f %% (%s), 0-100 km/h %.2f s"
              % (mode, t["speed_kmh"], t["limit"], g["grade_pct"] or float("nan"), g["limit"], a["time_s"]))
    slower = heavy.accel_time("hybrid")["time_s"] - base.accel_time("hybrid")["time_s"]
    print("+100 kg: 0-100 km/h %+.2f s" % slower)
    assert slower > 0, "a heavier car accelerates more slowly"

    step("4. Curves, named results: each gear over its own speeds")
    c1 = base.curve("hybrid", "tractive_force", gear=1, points=11)
    print("gear 1 up to %.1f km/h, %.0f N at launch" % (3.6 * max(c1.speed_m_s), c1.value[0]))
    e = base.components()["engine"]
    rated = e.rated_power()
    print("engine: %.1f kW at %.0f rpm" % (rated.power_w / 1e3, rated.speed_rad_s * 30 / 3.141592653589793))

    step("5. A drive cycle, backward (quasi-static)")
    sim = powertrain.BackwardSimulation(base)
    s = sim.run("UDDS")
    print("UDDS: %.2f L/100 km, SOC %.3f -> %.3f, audit error %.1e"
          % (s["fuel_l_per_100km"], s["soc_initial"], s["soc_final"], s["energy_audit"]["rel_error"]))
    table = sim.channels()                                     # one row per step
    print("%d steps, columns: %s ..." % (len(table), ", ".join(table.columns[:5])))
    try:
        df = table.to_pandas()
        print("pandas: mean traction power while driving %.1f kW" % (df["demand_power_w"].clip(lower=0).mean() / 1e3))
    except ImportError:
        print("(pandas not installed: the columns are", type(table["soc"]).__name__ + "s)")

    step("6. The same car forward (dynamic, a driver following the trace)")
    fw = powertrain.Sim(base).run_cycle("UDDS", dt_s=0.05)
    print("forward: %.4f kg fuel (backward %.4f kg), speed error RMS %.3f km/h"
          % (fw["fuel_kg"], s["fuel_kg"], fw["speed_rms_error_kmh"]))
    assert abs(fw["fuel_kg"] / s["fuel_kg"] - 1) < 0.05, "forward and backward drive the same car"

    step("7. Optimal energy management (DP) against the rule-based strategy")
    dp = powertrain.optimal_dp("paper000_hev", "UDDS", soc_points=61, soc0=s["soc_initial"])
    saved = 1 - dp["fuel_corrected_g"] / s["fuel_corrected_g"]
    print("DP: %.1f g corrected fuel, %.1f %% less than the rules" % (dp["fuel_corrected_g"], 100 * saved))
    assert dp["fuel_corrected_g"] <= s["fuel_corrected_g"] * 1.001, "the optimum is no worse than the rules"

    step("8. A real car from its spec sheet")
    ilx = powertrain.Powertrain.open(os.path.join(ROOT, "examples", "vehicles", "spec_acura_ilx_2022.json"))
    hw = powertrain.BackwardSimulation(ilx).run("HWFET")
    print("2022 Acura ILX on HWFET: %.1f g CO2/mi (EPA measured 177.2)" % (hw["co2_g_per_km"] * 1.609344))

    if args.plots:
        import powertrain.plot as pp
        if not pp.HAVE_MATPLOTLIB:
            print("\n(no matplotlib: no charts)")
            return 0
        os.makedirs(args.plots, exist_ok=True)
        pp.save(pp.traction_of(base, "hybrid"), os.path.join(args.plots, "traction.png"))
        pp.save(pp.cycle(list(table["time_s"]), [3.6 * v for v in table["speed_m_s"]], list(table["soc"]),
                         list(table["mode"])), os.path.join(args.plots, "udds.png"))
        print("\ncharts in", args.plots)
    return 0


if __name__ == "__main__":
    sys.exit(main())
