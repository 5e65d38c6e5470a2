#!/usr/bin/env python3
"""Convert the shared ADVISOR engine files into the project's engine schema.

Usage: convert_engines.py SHARED_COMPONENTS_DIR OUTPUT_DIR

Run once by hand; the outputs are committed. What changes (see README.md):
  * "type": "engine" and "model": "map" are added;
  * engine_si41_geo_1l: the map is the source's bsfc_g_kwh (the library
    derives fuel rate = BSFC * T * w / 3.6e6, ADVISOR's own conversion); the
    shared file's derived fuel_rate_g_s is dropped;
  * engine_ci60_mercedes_1p7l: the map is the source's fuel_rate_g_s;
  * derived or duplicate keys (speed_rpm, max_power_kw) are dropped, and the
    CI60's max_torque_curve_source is kept as a documentation key;
  * everything else (source, notes, *_note, *_layout) is kept as is.
"""
import json
import os
import sys

KEEP_FIRST = ["type", "model", "name", "fuel", "description", "source"]


def convert(doc, stem):
    out = {"type": "engine", "model": "map"}
    notes = list(doc.get("notes", []))
    for k, v in doc.items():
        if k in ("speed_rpm", "max_power_kw", "notes"):
            continue
        if stem == "engine_si41_geo_1l" and k in ("fuel_rate_g_s", "fuel_rate_note"):
            continue
        if k == "max_torque_curve_source":
            out["max_torque_curve_source_note"] = v
            continue
        out[k] = v
    if stem == "engine_si41_geo_1l":
        out["map_layout"] = "bsfc_g_kwh[i][j] at speed_rad_s[i] and torque_nm[j]"
        notes.append("Conversion: the map is the source's bsfc_g_kwh; the library derives the fuel rate as "
                     "bsfc_g_kwh * torque_nm * speed_rad_s / 3.6e6, as ADVISOR computes fc_fuel_map, and "
                     "interpolates the fuel rate bilinearly.")
        notes.append("Below the lowest torque row (6.8 Nm) the library holds that row's fuel rate (ADVISOR's clamp).")
    else:
        notes.append("Conversion: fuel_rate_g_s is the source map (hot engine); points above max_torque_nm are "
                     "kept but never reached, and the library's fit and optimal line ignore them.")
        notes.append("max_torque_nm exceeds the top torque row (183.03 Nm) by up to 4.07 Nm between 1600 and "
                     "3000 rpm; there the library extends the last torque segment linearly.")
    notes.append("Speed limits are the library defaults: stall 500 rpm, minimum running and idle 1000 rpm "
                 "(paper 001); max speed is the last speed_rad_s point.")
    notes.append("Dropped in conversion: speed_rpm (= speed_rad_s * 30/pi) and max_power_kw (recomputed by "
                 "the library from max_torque_nm).")
    out["notes"] = notes
    ordered = {k: out[k] for k in KEEP_FIRST if k in out}
    ordered.update({k: v for k, v in out.items() if k not in ordered})
    return ordered


def dump(doc):
    """JSON with one line per matrix row (readable diffs)."""
    lines = ["{"]
    items = list(doc.items())
    for n, (k, v) in enumerate(items):
        comma = "," if n + 1 < len(items) else ""
        if isinstance(v, list) and v and isinstance(v[0], list):
            rows = ",\n".join("    " + json.dumps(r) for r in v)
            lines.append('  %s: [\n%s\n  ]%s' % (json.dumps(k), rows, comma))
        elif isinstance(v, dict):
            inner = json.dumps(v, indent=2, ensure_ascii=False).replace("\n", "\n  ")
            lines.append("  %s: %s%s" % (json.dumps(k), inner, comma))
        else:
            lines.append("  %s: %s%s" % (json.dumps(k), json.dumps(v, ensure_ascii=False), comma))
    lines.append("}")
    return "\n".join(lines) + "\n"


def main(argv):
    src, dst = argv[1], argv[2]
    for stem in ("engine_si41_geo_1l", "engine_ci60_mercedes_1p7l"):
        with open(os.path.join(src, stem + ".json"), encoding="utf-8") as f:
            doc = json.load(f)
        with open(os.path.join(dst, stem + ".json"), "w", encoding="utf-8") as f:
            f.write(dump(convert(doc, stem)))


if __name__ == "__main__":
    main(sys.argv)
