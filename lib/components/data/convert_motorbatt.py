#!/usr/bin/env python3
"""Convert the shared ADVISOR motor and battery files into libpowertrain's
own "motor" and "battery" schemas (docs/json.md).

Usage: convert_motorbatt.py SHARED_COMPONENTS_DIR OUTPUT_DIR

Only numbers are taken; the `source` object and the caveats are kept as
documentation keys. Run by hand when the shared data change; the outputs are
committed."""
import json
import math
import os
import sys


def load(d, name):
    with open(os.path.join(d, name), encoding="utf-8") as f:
        return json.load(f)


def rpm_to_rad_s(rpm):
    # exact conversion (the shared file rounds rad/s to 6 decimals, which
    # makes its uniform 500 rpm grid non-uniform at 1e-9)
    return [n * math.pi / 30.0 for n in rpm]


def motor(src):
    speed = rpm_to_rad_s(src["speed_rpm"])
    return {
        "type": "motor",
        "description": src["description"],
        "source": src["source"],
        "notes": src["notes"] + [
            "Converted by lib/components/data/convert_motorbatt.py: speeds are speed_rpm x pi/30 at full precision "
            "(the shared file rounds them to 6 decimals); the continuous curve is ADVISOR mc_max_trq, the peak "
            "curve overtorque_factor x continuous.",
            "Efficiency entries at zero speed and at zero torque are placeholders and are not used: the library "
            "derives losses from the speed > 0, torque > 0 entries as ADVISOR does (docs/models.md).",
        ],
        "speed_rad_s": speed,
        "speed_rpm_note": "the same axis in rpm: %s" % src["speed_rpm"],
        "max_torque_nm": src["max_torque_continuous_nm"],
        "max_gen_torque_nm": src["max_regen_torque_nm"],
        "max_gen_torque_note": src["max_regen_torque_note"],
        "overtorque_factor": src["overtorque_factor"],
        "overtorque_note": src["overtorque_note"],
        "efficiency": {
            "speed_rad_s": speed,
            "torque_nm": src["torque_nm"],
            "efficiency": src["efficiency"],
        },
        "efficiency_layout": src["efficiency_layout"],
        "inertia_kg_m2": src["inertia_kg_m2"],
        "inertia_note": src["inertia_note"],
        "time_constant_s": 0,
        "time_constant_note": "not given by the source; 0 means the torque follows the command at once",
        "mass_kg": src["mass_kg"],
        "mass_note": src["mass_note"],
        "electrical_limits_note": "source limits not modelled by the motor itself: max current %s A, min voltage %s V"
        % (src["max_current_a"], src["min_voltage_v"]),
    }


def battery_common(src, modules, modules_note):
    return {
        "type": "battery",
        "description": src["description"] + " (pack of %d modules in series)" % modules,
        "source": src["source"],
        "chemistry_note": src["chemistry"],
        "module_note": src["module"],
        "cells_in_series_per_module": src["cells_in_series_per_module"],
        "modules_in_series": modules,
        "modules_in_series_note": modules_note,
        "strings_in_parallel": 1,
    }


def nimh(src):
    d = battery_common(src, 20, "default pack: Honda Insight (MY2000), 20 modules, 144 V nominal (source pack_examples; "
                                "Toyota Prius 1998: 40 modules)")
    d.update({
        "notes": ["Converted by lib/components/data/convert_motorbatt.py; all electrical values per module, the pack "
                  "is modules_in_series x module.", src["resistance_note"]],
        "soc": src["soc"],
        "temperature_c": src["temperature_c"],
        "temperature_note": src["temperature_note"],
        "voc_v": src["voc_v"],
        "r_dis_ohm": src["r_dis_ohm"],
        "r_chg_ohm": src["r_chg_ohm"],
        "table_layout": src["table_layout"],
        "capacity_ah": src["capacity_ah"],
        "capacity_note": src["capacity_note"],
        "coulombic_efficiency": src["coulombic_efficiency"],
        "min_voltage_v": src["min_voltage_v"],
        "max_voltage_v": src["max_voltage_v"],
        "module_mass_kg": src["module_mass_kg"],
        "module_mass_note": src["module_mass_note"],
        "heat_capacity_note": "%s J/(kg K) (thermal model not implemented)" % src["heat_capacity_j_kg_k"],
    })
    return d


def li7(src):
    d = battery_common(src, src["default_module_count"], "source default_module_count (ADVISOR ess_module_num)")
    d.update({
        "notes": src["notes"] + ["Converted by lib/components/data/convert_motorbatt.py; all electrical values per "
                                 "module. The tables are used at temperature_c, interpolated linearly between the "
                                 "temperature_axis_c rows at construction."],
        "soc": src["soc"],
        "temperature_axis_c": src["temperature_c"],
        "temperature_c": 25,
        "voc_v": src["voc_v"],
        "r_dis_ohm": src["r_dis_ohm"],
        "r_chg_ohm": src["r_chg_ohm"],
        "table_layout": src["table_layout"].replace("temperature_c[i]", "temperature_axis_c[i]"),
        "capacity_ah": src["capacity_ah"],
        "capacity_note": src["capacity_note"].replace("temperature_c", "temperature_axis_c"),
        "coulombic_efficiency": src["coulombic_efficiency"],
        "coulombic_efficiency_note": src["coulombic_efficiency_note"].replace("temperature_c", "temperature_axis_c"),
        "min_voltage_v": src["min_voltage_v"],
        "max_voltage_v": src["max_voltage_v"],
        "module_mass_kg": src["module_mass_kg"],
        "heat_capacity_note": "%s J/(kg K) (thermal model not implemented)" % src["heat_capacity_j_kg_k"],
    })
    return d


def main(argv):
    src_dir, out_dir = argv[1], argv[2]
    jobs = [("motor_pm25_mannesmann_sachs.json", motor), ("battery_nimh6_insight.json", nimh),
            ("battery_li7_saft.json", li7)]
    for name, fn in jobs:
        doc = fn(load(src_dir, name))
        with open(os.path.join(out_dir, name), "w", encoding="utf-8") as f:
            json.dump(doc, f, indent=2, ensure_ascii=False)
            f.write("\n")


if __name__ == "__main__":
    main(sys.argv)
