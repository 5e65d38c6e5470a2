#!/usr/bin/env python3
"""Validate the spec-sheet builder against EPA's measured CO2 (issue 13).

Usage: scripts/validate_epa.py EPA_DIR [--out docs/validation-epa.md]
       [--svg docs/images/validation_epa.svg] [--csv FILE] [--lib PATH]

EPA_DIR holds epa_2022_dev.csv (EPA's 2022 test car list, columns in its
README). Every car is built from its spec-sheet fields only, through
pt_spec_to_powertrain_json (the same builder as `powertrain spec`), with the
library's generic defaults held across the whole set, and run backward over
the FTP-75 as EPA runs it (pt_backward_ftp75: cold bag 1 from 25 C, bag 2,
the 10-minute soak, hot bag 3) and the HWFET. Standard library only (the
Python bindings of this tree); writes the report and an SVG scatter plot
drawn by hand.

FTP-75 composite: EPA weights the bags 0.43 x (bag 1 + bag 2) / (their
miles) for the cold start + 0.57 x (bag 3 + bag 2) / (their miles) hot
(40 CFR 600.113), computed by the library (the engine's thermal state,
docs/models.md "Engine thermal state", one set of physical defaults for
every car). The report also gives the hot-start composite (bag 1 = bag 3 of
a fully warm engine), which is what the library could compute before.
"""
import argparse
import csv
import json
import math
import os
import statistics
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
sys.path.insert(0, os.path.join(ROOT, "bindings", "python"))

MILE_M = 1609.344


def transmission_type(text):
    """EPA's transmission text -> the builder's type."""
    t = text.lower()
    if "continuously variable" in t:
        return "cvt"
    if "automated manual" in t:
        return "dct"
    if "manual" in t:
        return "manual"
    return "automatic"  # "Automatic", "Semi-Automatic" (torque-converter automatics)


def drive_of(text):
    t = text.lower()
    if "front" in t:
        return "front"
    if "rear" in t:
        return "rear"
    return "all"


def spec_of(row):
    """A spec sheet from one row: only the spec-sheet fields."""
    tr = transmission_type(row["transmission"])
    spec = {
        "type": "spec_sheet",
        "name": "%s %s %s" % (row["make"], row["model"], row["test_vehicle"]),
        "test_weight_lb": float(row["etw_lb"]),
        "coast_down": {"a_lbf": float(row["coef_a_lbf"]), "b_lbf_per_mph": float(row["coef_b_lbf_mph"]),
                       "c_lbf_per_mph2": float(row["coef_c_lbf_mph2"])},
        "rated_power_hp": float(row["rated_hp"]),
        "displacement_l": float(row["displacement_l"]),
        "transmission": tr,
        "axle_ratio": float(row["axle_ratio"]),
        "nv_ratio_rpm_per_mph": float(row["nv_ratio"]),
        "drive": drive_of(row["drive"]),
    }
    if row["cylinders"].strip():
        spec["cylinders"] = int(float(row["cylinders"]))
    if tr != "cvt":
        spec["gears"] = int(float(row["gears"]))
    return spec




def ftp_composite(y1c, y2, y3, d1, d2, d3):
    """EPA's FTP-75 weighting per mile (40 CFR 600.113): 0.43 cold (bags 1+2), 0.57 hot (bags 3+2)."""
    return 0.43 * (y1c + y2) / (d1 + d2) + 0.57 * (y3 + y2) / (d3 + d2)


def run_car(pt, spec, cycles, baseline=False):
    """{"ftp" (cold-start composite), "ftp_hot", "hwy" (g CO2 per mile), "bags", "misses"} for one
    spec sheet; with baseline the library before issue 13, hot (its "ftp" is the hot composite)."""
    doc = pt.spec_to_powertrain(spec)
    if baseline:  # the library before issue 13: the built-in 1991 1.0 L map scaled by power, no shift map
        doc["engine"] = {"builtin": "engine_si41_geo_1l", "scale": {"power_w": doc["engine"]["rated_power_w"]}}
        del doc["gearbox"]["shift_map"]
        doc["accessories"]["mechanical_w"] = 0
    car = pt.Powertrain.from_json(json.dumps(doc))
    out = {"misses": 0, "doc": doc}
    with pt.BackwardSimulation(car) as sim:
        f = sim.ftp75()  # cold bag 1 from 25 C, bag 2, 600 s soak, bag 3 (the library's defaults)
        k = sim.summary()["co2_g_per_g_fuel"]
        out["misses"] += int(f["misses"])
        out["bags"] = f
        g_mi = k * MILE_M / 1000.0  # g fuel / km -> g CO2 / mi
        out["ftp_hot"] = f["hot_composite_fuel_g_per_km"] * g_mi
        out["ftp"] = out["ftp_hot"] if baseline else f["composite_co2_g_per_km"] * MILE_M / 1000.0
        # the library's weighting, checked against this script's own (EPA's formula, 40 CFR 600.113)
        mine = ftp_composite(f["bag1_fuel_g"], f["bag2_fuel_g"], f["bag3_fuel_g"], f["bag1_distance_m"],
                             f["bag2_distance_m"], f["bag3_distance_m"]) * k * MILE_M
        assert abs(mine - f["composite_co2_g_per_km"] * MILE_M / 1000.0) <= 1e-9 * mine, (mine, f)
        s = sim.run(cycles["HWFET"])
        out["misses"] += s["misses"]["count"]
        out["hwy"] = s["co2_g_per_km"] * MILE_M / 1000.0
    car.close()
    return out


def pct(x, q):
    xs = sorted(x)
    if not xs:
        return float("nan")
    k = (len(xs) - 1) * q
    f = math.floor(k)
    c = min(f + 1, len(xs) - 1)
    return xs[f] + (xs[c] - xs[f]) * (k - f)


def stats(errors):
    a = [abs(e) for e in errors]
    return {"n": len(errors), "median_abs": pct(a, 0.5), "p90_abs": pct(a, 0.9),
            "bias": statistics.mean(errors) if errors else float("nan"),
            "median": pct(errors, 0.5)}


POWER_CLASSES = [(0, 110), (110, 150), (150, 200), (200, 300), (300, 1e9)]


def kw_per_l(row):
    return float(row["rated_hp"]) * HP_W / 1000.0 / float(row["displacement_l"])


HP_W = 745.69987158227022


def explain(r):
    """Short, rule-based reasons why a car may sit far from its measurement."""
    row, spec, doc = r["row"], r["spec"], r["doc"]
    kwl = kw_per_l(row)
    tech = doc["engine"]["technology"]
    why = []
    if 65 <= kwl <= 82:
        why.append("%.0f kW/L lies where NA and detuned turbo engines overlap; auto chose %s" % (kwl, tech))
    if kwl >= 95:
        why.append("highly boosted (%.0f kW/L): no extra part-load losses of high boost in the generic line" % kwl)
    if float(row["displacement_l"]) >= 4.5:
        why.append("large engine (%.1f L): cylinder deactivation, if fitted, is not modelled" % float(row["displacement_l"]))
    if spec["transmission"] == "manual":
        why.append("manual: the test driver's shift points are not known (light-load upshift at 1500 rpm assumed)")
    if spec["transmission"] == "cvt":
        why.append("CVT as 12 fixed ratios at a constant efficiency 0.92")
    if r["ftp_err"] < -0.08:
        why.append("city run without cold start or converter slip")
    if float(row["etw_lb"]) >= 4500:
        why.append("heavy (%.0f lb)" % float(row["etw_lb"]))
    return "; ".join(why) if why else "no single cause identified"


def table(lines, header):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(str(c) for c in l) + " |" for l in lines]
    return out


def group_rows(ok, key):
    groups = {}
    for r in ok:
        groups.setdefault(key(r), []).append(r)
    lines = []
    for name in sorted(groups, key=str):
        g = groups[name]
        f, h = stats([r["ftp_err"] for r in g]), stats([r["hwy_err"] for r in g])
        lines.append([name, len(g), "%.1f" % (100 * f["median_abs"]), "%+.1f" % (100 * f["bias"]),
                      "%.1f" % (100 * h["median_abs"]), "%+.1f" % (100 * h["bias"])])
    return lines


def svg_scatter(ok, path):
    """Predicted against measured CO2, FTP and HWFET side by side (hand-written SVG)."""
    W, H, M = 360, 340, 50
    lo, hi = 100.0, 650.0
    def xy(px, meas, pred):
        x = px + M + (meas - lo) / (hi - lo) * (W - 1.4 * M)
        y = H - M - (pred - lo) / (hi - lo) * (H - 1.6 * M)
        return x, y
    parts = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" '
             'font-size="11">' % (2 * W, H), '<rect width="100%" height="100%" fill="white"/>']
    for panel, (key, meas_key, title) in enumerate((("ftp", "ftp_co2_g_mi", "FTP-75 (composite, cold start)"),
                                                   ("hwy", "hwy_co2_g_mi", "HWFET"))):
        px = panel * W
        x0, y0 = xy(px, lo, lo)
        x1, y1 = xy(px, hi, hi)
        parts.append('<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="none" stroke="#444"/>'
                     % (x0, y1, x1 - x0, y0 - y1))
        for f, dash in ((1.0, ""), (1.1, ' stroke-dasharray="4 3"'), (0.9, ' stroke-dasharray="4 3"')):
            a = xy(px, lo, lo * f)
            b = xy(px, hi / f if f > 1 else hi, hi if f > 1 else hi * f)
            parts.append('<line x1="%.1f" y1="%.1f" x2="%.1f" y2="%.1f" stroke="#888"%s/>' % (a + b + (dash,)))
        for v in range(100, 651, 100):
            xa, ya = xy(px, v, lo)
            parts.append('<text x="%.1f" y="%.1f" text-anchor="middle">%d</text>' % (xa, ya + 14, v))
            xb, yb = xy(px, lo, v)
            parts.append('<text x="%.1f" y="%.1f" text-anchor="end">%d</text>' % (xb - 4, yb + 4, v))
        colours = {"automatic": "#1f77b4", "cvt": "#2ca02c", "dct": "#ff7f0e", "manual": "#d62728"}
        for r in ok:
            x, y = xy(px, float(r["row"][meas_key]), r[key])
            parts.append('<circle cx="%.1f" cy="%.1f" r="2.3" fill="%s" fill-opacity="0.7"/>'
                         % (x, y, colours[r["spec"]["transmission"]]))
        parts.append('<text x="%.1f" y="16" text-anchor="middle" font-size="13">%s</text>' % (px + W / 2, title))
        parts.append('<text x="%.1f" y="%d" text-anchor="middle">measured CO2, g/mi</text>' % (px + W / 2, H - 12))
        parts.append('<text x="%d" y="%.1f" transform="rotate(-90 %d %.1f)" text-anchor="middle">predicted CO2, '
                     'g/mi</text>' % (px + 14, H / 2, px + 14, H / 2))
        for i, (name, c) in enumerate(colours.items()):
            parts.append('<circle cx="%.1f" cy="%d" r="3" fill="%s"/><text x="%.1f" y="%d">%s</text>'
                         % (px + M + 10, 34 + 13 * i, c, px + M + 16, 38 + 13 * i, name))
    parts.append("</svg>")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write("\n".join(parts) + "\n")


def fmt_stats(st):
    return "%.1f %%" % (100 * st["median_abs"]), "%.1f %%" % (100 * st["p90_abs"]), "%+.1f %%" % (100 * st["bias"])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("epa_dir")
    ap.add_argument("--out", default=os.path.join(ROOT, "docs", "validation-epa.md"))
    ap.add_argument("--svg", default=os.path.join(ROOT, "docs", "images", "validation_epa.svg"))
    ap.add_argument("--csv", default=None, help="also write the per-car results here")
    ap.add_argument("--lib", default=None, help="libpowertrain.so to use (else PT_LIBRARY or the build tree)")
    ap.add_argument("--no-baseline", action="store_true", help="skip the run with the built-in SI41 map")
    args = ap.parse_args()
    if args.lib:
        os.environ["PT_LIBRARY"] = args.lib
    elif "PT_LIBRARY" not in os.environ:
        cand = os.path.join(ROOT, "build", "lib", "libpowertrain.so")
        if os.path.exists(cand):
            os.environ["PT_LIBRARY"] = cand
    import powertrain as pt

    rows = list(csv.DictReader(open(os.path.join(args.epa_dir, "epa_2022_dev.csv"), newline="")))
    cycles = {"UDDS": pt.Cycle.builtin("UDDS"), "HWFET": pt.Cycle.builtin("HWFET")}
    results = []
    t0 = time.perf_counter()
    for row in rows:
        r = {"row": row, "spec": spec_of(row)}
        try:
            r.update(run_car(pt, r["spec"], cycles))
            r["ftp_err"] = r["ftp"] / float(row["ftp_co2_g_mi"]) - 1.0
            r["hwy_err"] = r["hwy"] / float(row["hwy_co2_g_mi"]) - 1.0
        except pt.PowertrainError as exc:
            r["error"] = str(exc)
        results.append(r)
    wall = time.perf_counter() - t0
    ok = [r for r in results if "error" not in r]
    ftp = stats([r["ftp_err"] for r in ok])
    ftp_hot = stats([r["ftp_hot"] / float(r["row"]["ftp_co2_g_mi"]) - 1.0 for r in ok])
    hwy = stats([r["hwy_err"] for r in ok])
    base = None
    if not args.no_baseline:
        be = []
        for r in ok:
            try:
                b = run_car(pt, r["spec"], cycles, baseline=True)
                be.append((b["ftp"] / float(r["row"]["ftp_co2_g_mi"]) - 1.0, b["hwy"] / float(r["row"]["hwy_co2_g_mi"]) - 1.0))
            except pt.PowertrainError:
                pass
        base = (stats([e[0] for e in be]), stats([e[1] for e in be]), len(be))
    misses = sum(r["misses"] for r in ok)
    print("cars %d, built and run %d, failed %d, %d missed steps, %.1f ms per car (Python, both cycles)" %
          (len(results), len(ok), len(results) - len(ok), misses, 1000 * wall / max(1, len(results))))
    for name, st in (("FTP", ftp), ("FTPhot", ftp_hot), ("HWFET", hwy)):
        print("%-6s median |err| %5.1f %%  P90 %5.1f %%  bias %+5.1f %%" %
              (name, 100 * st["median_abs"], 100 * st["p90_abs"], 100 * st["bias"]))
    for r in results:
        if "error" in r:
            print("FAILED", r["spec"]["name"], r["error"])
    if args.csv:
        with open(args.csv, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["name", "transmission", "technology", "kw_per_l", "ftp_meas", "ftp_pred", "ftp_err",
                        "hwy_meas", "hwy_pred", "hwy_err", "misses"])
            for r in ok:
                row = r["row"]
                w.writerow([r["spec"]["name"], r["spec"]["transmission"], r["doc"]["engine"]["technology"],
                            "%.1f" % kw_per_l(row), row["ftp_co2_g_mi"], "%.1f" % r["ftp"], "%.4f" % r["ftp_err"],
                            row["hwy_co2_g_mi"], "%.1f" % r["hwy"], "%.4f" % r["hwy_err"], r["misses"]])
    svg_scatter(ok, args.svg)
    write_report(args, rows, results, ok, ftp, hwy, base, misses, wall, ftp_hot)
    return 0


def target_ok(st):
    return st["median_abs"] <= 0.04 and st["p90_abs"] <= 0.10 and abs(st["bias"]) <= 0.02


def write_report(args, rows, results, ok, ftp, hwy, base, misses, wall, ftp_hot):
    L = []
    rel_svg = os.path.relpath(args.svg, os.path.dirname(os.path.abspath(args.out)))
    L += ["# Validation against EPA: real cars from their spec sheets",
          "",
          "Generated by `scripts/validate_epa.py EPA_DIR` (do not edit by hand). Every car of EPA's 2022",
          "development set (`epa_2022_dev.csv`, %d conventional gasoline cars; its README explains the" % len(rows),
          "columns) is built from its spec-sheet fields only (test weight, coast-down A/B/C, rated",
          "power, displacement, cylinders, transmission type and gears, axle and N/V ratios, drive) by",
          "the library's spec-sheet builder (`pt_spec_to_powertrain_json`, docs/json.md \"spec_sheet\"),",
          "with its generic defaults held across the whole set, and run by the backward simulation",
          "over the FTP-75 as EPA runs it (`pt_backward_ftp75`: bag 1 from a cold start at 25 °C, bag 2,",
          "the 10-minute soak, hot bag 3, EPA's weighting) and the HWFET (hot). The CO2 is the",
          "library's: fuel × 3.173 g/g (gasoline).",
          "",
          "## Result",
          ""]
    L += table([["FTP-75 composite (cold start, EPA's bags)", *fmt_stats(ftp), "met" if target_ok(ftp) else "not met"],
                ["FTP-75 composite, hot start (as before the thermal state)", *fmt_stats(ftp_hot),
                 "met" if target_ok(ftp_hot) else "not met"],
                ["HWFET", *fmt_stats(hwy), "met" if target_ok(hwy) else "not met"]],
               ["test", "median abs. error", "90th percentile", "bias (mean error)", "targets ≤ 4 %, ≤ 10 %, ±2 %"])
    L += ["",
          "%d of %d cars built and ran (%d missed steps in all runs). %.1f ms per car for the build and" %
          (len(ok), len(results), misses, 1000 * wall / max(1, len(results))),
          "both cycles through the Python binding; the C benchmark `tests/benchmarks/bench_spec.c`",
          "(`meson test -C build --benchmark spec`) measures the spec sheet to FTP + HWFET in C.",
          ""]
    if base:
        L += ["Before (the same cars and builder, with the only gasoline engine the library had, the",
              "1991 1.0 L ADVISOR map `engine_si41_geo_1l` scaled to each car's power, no shift map, no",
              "accessories; %d cars): FTP median |error| %.1f %%, bias %+.1f %%; HWFET median |error| %.1f %%," %
              (base[2], 100 * base[0]["median_abs"], 100 * base[0]["bias"], 100 * base[1]["median_abs"]),
              "bias %+.1f %%. (Issue 13 reported +55-65 %% FTP and +65-70 %% HWFET for the library as it" %
              (100 * base[1]["bias"]),
              "was, with least-fuel gears and idle at 1000 rpm.)",
              ""]
    med = lambda key: statistics.median(r["bags"][key] for r in ok)
    bag1_extra = statistics.median(r["bags"]["bag1_fuel_g"] / r["bags"]["bag1_hot_fuel_g"] - 1.0 for r in ok)
    warm = [r["bags"]["warmup_s"] for r in ok]
    L += ["The cold start (median over the cars): the composite is %.1f %% above the hot-start one" %
          (100 * med("cold_start_share")),
          "(EPA's own bag data put the cold start at about 3 %% of FTP fuel, issue 13); bag 1 uses %.1f %% more" %
          (100 * bag1_extra),
          "fuel than it would warm; the thermostat opens after %.0f s (%d of %d cars within bags 1-2); bag 3" %
          (statistics.median(w if w >= 0 else 1e9 for w in warm), sum(1 for w in warm if w >= 0), len(ok)),
          "starts at %.1f °C after the soak. The FTP bias moved from %+.1f %% (hot start) to %+.1f %%; the rest" %
          (med("temp_bag3_start_c"), 100 * ftp_hot["bias"], 100 * ftp["bias"]),
          "of the city gap is what the last section lists (converter slip, transients, light-load losses).",
          "",
          "![predicted against measured CO2](%s)" % rel_svg,
          "",
          "Predicted against measured CO2 per car (g/mi); the solid line is equality, the dashed lines",
          "±10 %.",
          "",
          "## By transmission, power class and engine technology",
          ""]
    hdr = ["group", "cars", "FTP median abs. error %", "FTP bias %", "HWFET median abs. error %", "HWFET bias %"]
    L += table(group_rows(ok, lambda r: r["spec"]["transmission"]), hdr)
    L += [""]

    def pclass(r):
        p = float(r["row"]["rated_hp"]) * HP_W / 1000.0
        for lo, hi in POWER_CLASSES:
            if lo <= p < hi:
                return "%s kW" % ("%d-%d" % (lo, hi) if hi < 1e8 else "≥ %d" % lo)
    L += table(group_rows(ok, pclass), ["rated power"] + hdr[1:])
    L += [""]
    L += table(group_rows(ok, lambda r: r["doc"]["engine"]["technology"] + " (auto)"), ["technology"] + hdr[1:])
    L += ["",
          "## Worst cars",
          "",
          "The 12 largest absolute errors of either test, with the reasons the builder's rules can",
          "name (they are not fitted or checked per car):",
          ""]
    worst = sorted(ok, key=lambda r: -max(abs(r["ftp_err"]), abs(r["hwy_err"])))[:12]
    L += table([[r["spec"]["name"], r["spec"]["transmission"], "%.0f" % kw_per_l(r["row"]),
                 "%+.1f" % (100 * r["ftp_err"]), "%+.1f" % (100 * r["hwy_err"]), explain(r)] for r in worst],
               ["car", "transmission", "kW/L", "FTP err %", "HWFET err %", "likely causes"])
    L += [""]
    L += METHOD.split("\n")
    with open(args.out, "w") as f:
        f.write("\n".join(L) + "\n")


METHOD = """## What is compared, and what the library cannot do yet

**FTP-75 composite.** EPA weights the bags 0.43 × (bag 1 + bag 2)/(their miles), the cold
start, + 0.57 × (bag 3 + bag 2)/(their miles), hot (40 CFR 600.113). The library runs them
(`pt_backward_ftp75`, docs/models.md "Engine thermal state"): bags 1 and 2 are the UDDS from
a cold start at 25 °C (EPA's 68-86 °F), bag 3 its first 505 s again after the 10-minute
soak with the engine off, from the temperature the soak leaves; the script checks the
library's weighting against its own (`ftp_composite`). The engine's thermal state is one
lumped temperature (block, coolant and oil; heat capacity 40 kJ/K per litre of
displacement) warmed by 30 % of the fuel's heat, losing heat to the ambient (9 W/K per
litre), held at 90 °C by an ideal thermostat; while cold, the engine's friction rises with
its oil's viscosity (SAE 0W-20 by ASTM D341) to the power 0.24 (Shayler et al.), and the
added friction torque is an added load on the same engine. The same physical defaults for
every car; nothing was fitted to this set. Not modelled: the enrichment and spark retard
of catalyst light-off, an oil temperature lagging the coolant.

**Missing in the model, in order of their effect on the city cycle:**

1. *Torque converter*: slip in the low gears and at launch, the converter's drag at idle in
   Drive (K-factor and torque-ratio curves, lock-up schedule). Today an automatic is a
   locked gearbox with a slipping launch clutch at the engine's minimum running speed. The
   operating point of a converter belongs to `lib/powertrain/operating_point.c` and the
   backward simulation (a state carried from step to step for its lock-up, as the engine's
   temperature is now).
2. *Transients*: acceleration enrichment and the fuel of gear changes; the backward model
   is quasi-static.
3. *Gearbox losses* are a constant efficiency per gear; real ones have a drag torque (spin
   losses) that weighs more at light load (city) than on the highway.

**Chosen on this development set (global values, the same for every car):** p0, e0 and
e1 of the generic `na_si` and `turbo_si` engines, within the physical ranges of
docs/models.md "Generic engines", on the HWFET results only: the highway test is hot and
steady with the converter locked, which the library models completely, so the engine is
calibrated where nothing is missing, and the city gap shows what is. The accessory load
(600 W, in a 300-700 W range), the gear efficiencies (automatic 0.96, DCT 0.97, manual
0.975, CVT 0.92, within 0.88-0.98) and the light-load upshift lines of CVTs (1100 rpm) and
manuals (1500 rpm) were chosen on both tests. Everything else comes from physics or the
literature (docs/models.md). Nothing depends on the make or the car; acceptance is
measured on other cars of EPA's list, which the project does not have.
"""


if __name__ == "__main__":
    sys.exit(main())
