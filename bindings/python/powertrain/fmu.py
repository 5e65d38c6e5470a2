"""Export a powertrain as an FMI 3.0 or FMI 2.0 co-simulation FMU for test
benches and simulators (include/powertrain/fmu.h, docs/fmu.md).

    import powertrain.fmu
    powertrain.fmu.export("paper000_hev", "car.fmu")               # built-in name, file, dict or Powertrain
    powertrain.fmu.export("my_car.json", "car2.fmu", fmi=2, step_s=0.05)
    for v in powertrain.fmu.variables("paper000_hev"):
        print(v["name"], v["causality"], v["unit"], v["description"])

As a program: ``python3 -m powertrain.fmu export VEHICLE OUT.fmu [--fmi 3|2]
[--step S]``, or ``python3 -m powertrain.fmu variables VEHICLE`` for the
Markdown table of docs/fmu.md.
"""
import argparse
import os
import xml.etree.ElementTree as ET

from ._native import call_text, check as _check, lib
from .powertrain_ import Powertrain


def _powertrain(vehicle):
    """A Powertrain from a Powertrain, a dict, a file path or a built-in name
    (the caller closes the ones made here: returned with True)."""
    if isinstance(vehicle, Powertrain):
        return vehicle, False
    if isinstance(vehicle, dict):
        return Powertrain.from_json(vehicle), True
    if os.path.exists(vehicle):
        return Powertrain.from_file(vehicle), True
    return Powertrain.builtin(vehicle), True


def _with_powertrain(vehicle, fn):
    p, owned = _powertrain(vehicle)
    try:
        return fn(p)
    finally:
        if owned:
            p.close()


def export(vehicle, path, fmi=3, step_s=0.01):
    """Write the FMU of `vehicle` to `path` (FMI `fmi` = 3 or 2, communication
    step `step_s` in seconds); returns the path."""
    path = os.fspath(path)
    _with_powertrain(vehicle, lambda p: _check(lib.pt_fmu_export(path.encode(), p._h, int(fmi), float(step_s))))
    return path


def model_description(vehicle, fmi=3, step_s=0.01):
    """The modelDescription.xml the FMU of `vehicle` holds, as text."""
    return _with_powertrain(vehicle, lambda p: call_text(lib.pt_fmu_model_description, p._h, int(fmi), float(step_s)))


def variables(vehicle, fmi=3):
    """The FMU's variables in model-description order, each a dict: name,
    value_reference, causality, variability, unit ("" dimensionless), start
    (None for outputs), description."""
    root = ET.fromstring(model_description(vehicle, fmi))
    out = []
    for v in root.find("ModelVariables"):
        real = v if fmi == 3 else v.find("Real")
        start = real.get("start")
        out.append({"name": v.get("name"), "value_reference": int(v.get("valueReference")),
                    "causality": v.get("causality"), "variability": v.get("variability"),
                    "unit": real.get("unit", ""), "start": float(start) if start is not None else None,
                    "description": v.get("description", "")})
    return out


def variables_markdown(vehicle):
    """The variable table of docs/fmu.md (FMI 3 value references; the start
    values are those of `vehicle`)."""
    rows = ["| name | value reference | causality | variability | unit | start | description |",
            "|---|---|---|---|---|---|---|"]
    for v in variables(vehicle):
        start = "" if v["start"] is None else "%.10g" % v["start"]
        rows.append("| `%s` | %d | %s | %s | %s | %s | %s |" % (
            v["name"], v["value_reference"], v["causality"], v["variability"], v["unit"] or "1", start,
            v["description"].replace("|", "\\|")))
    return "\n".join(rows) + "\n"


def _main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m powertrain.fmu", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    e = sub.add_parser("export", help="write the FMU of a vehicle")
    e.add_argument("vehicle")
    e.add_argument("out")
    e.add_argument("--fmi", type=int, choices=[3, 2], default=3)
    e.add_argument("--step", type=float, default=0.01)
    t = sub.add_parser("variables", help="the Markdown table of the FMU's variables")
    t.add_argument("vehicle")
    a = ap.parse_args(argv)
    if a.command == "export":
        print(export(a.vehicle, a.out, a.fmi, a.step))
    else:
        print(variables_markdown(a.vehicle), end="")


if __name__ == "__main__":
    _main()
