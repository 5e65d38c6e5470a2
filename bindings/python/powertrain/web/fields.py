"""The inputs of paper 000's windows (its Table 1, plus the engine, the
battery, the coupler and the targets) as editable fields of a powertrain
document: where each lives (a JSON pointer), its unit on the page, and the
valid range as docs/json.md states it (tests/python/test_web_fields.py
checks each range against that page, so the two cannot drift apart). The
range is shown, not enforced: the library validates every edit and its own
message is what the page shows.
"""
import json
import math

RPM = 60.0 / (2.0 * math.pi)   # rad/s -> rpm

# id, label, symbol, JSON pointer, unit on the page, page value per SI unit,
# kind ("number", "list" of numbers, "integer"), range text of docs/json.md (up to its first ";")
FIELDS = [
    ("mass", "Vehicle mass", "m", "/vehicle/mass_kg", "kg", 1.0, "number", "(0, 1e6]"),
    ("cd", "Drag coefficient", "C_D", "/vehicle/drag_coefficient", "", 1.0, "number", "[0, 3]"),
    ("area", "Frontal area", "A", "/vehicle/frontal_area_m2", "m²", 1.0, "number", "(0, 50]"),
    ("f", "Rolling resistance coeff.", "f", "/vehicle/rolling_resistance_coefficient", "", 1.0, "number", "[0, 1]"),
    ("radius", "Wheel radius", "r", "/vehicle/wheel_radius_m", "m", 1.0, "number", "[0.05, 5]"),
    ("delta", "Rotating-mass factor", "δ", "/vehicle/rotating_mass_factor", "", 1.0, "number", "[1, 3]"),
    ("final_drive", "Final drive ratio", "i_0", "/gearbox/final_drive_ratio", "", 1.0, "number", "(0, 1000]"),
    ("ratios", "Gear ratios", "i_1, i_2, …", "/gearbox/ratios", "", 1.0, "list",
     "1 to 32 numbers in (0, 1000], strictly decreasing (`ratios[0]` is 1st gear)"),
    ("eta_t", "Transmission efficiency", "η_t", "/gearbox/efficiency", "", 1.0, "list",
     "one number in (0, 1] for every gear, or an array of one per gear"),
    ("motor_rated", "Motor rated power", "P_e", "/motor/rated_power_w", "kW", 1e-3, "number", "> 0"),
    ("motor_peak", "Motor peak power", "P_emax", "/motor/peak_power_w", "kW", 1e-3, "number", ">= rated_power_w"),
    ("motor_base", "Motor base speed", "n_e", "/motor/base_speed_rad_s", "rpm", RPM, "number",
     "> 0, <= max_speed_rad_s"),
    ("motor_max", "Motor max speed", "n_emax", "/motor/max_speed_rad_s", "rpm", RPM, "number", "> 0"),
    ("engine_power", "Engine rated power (map scaled)", "P_ice", "/engine/scale/power_w", "kW", 1e-3, "number",
     "> 0 (the map scaled to it by pt_engine_scale_power)"),
    ("engine_inertia", "Engine inertia", "J_e", "/engine/inertia_kg_m2", "kg·m²", 1.0, "number", ">= 0"),
    ("coupler_s1", "Coupler ratio S1 (engine)", "S_1", "/coupler/ratio_1", "", 1.0, "number", "(0, 1000]"),
    ("coupler_s2", "Coupler ratio S2 (motor)", "S_2", "/coupler/ratio_2", "", 1.0, "number", "(0, 1000]"),
    ("battery_series", "Battery modules in series", "N_s", "/battery/modules_in_series", "", 1.0, "integer",
     "integer in [1, 100000]"),
    ("target_top_speed", "Target top speed", "u_max", "/targets/top_speed_kmh", "km/h", 1.0, "number", "(0, 1000]"),
    ("target_grade", "Target grade", "i_max", "/targets/max_grade_pct", "%", 1.0, "number", "(0, 1000]"),
    ("target_grade_speed", "Speed on the target grade", "u_p", "/targets/grade_speed_kmh", "km/h", 1.0, "number",
     "[0, 1000)"),
    ("target_accel", "Target 0–100 km/h", "t", "/targets/accel_0_100_s", "s", 1.0, "number", "(0, 1000]"),
]
KEYS = ("id", "label", "symbol", "pointer", "unit", "scale", "kind", "range")
BY_ID = {f[0]: dict(zip(KEYS, f)) for f in FIELDS}


class FieldError(ValueError):
    """An edit the page sent that is not a number (the library never sees it)."""

    def __init__(self, field, message):
        super().__init__("%s: %s" % (field["pointer"], message))
        self.pointer = field["pointer"]


def _parts(pointer):
    return pointer.strip("/").split("/")


def lookup(resolved, pointer):
    """The value at a pointer of a resolved document (None where absent)."""
    node = resolved
    for p in _parts(pointer):
        if not isinstance(node, dict) or p not in node:
            return None
        node = node[p]
    return node


def _to_page(field, value):
    if value is None:
        return None
    if isinstance(value, list):
        return [_round(v * field["scale"]) for v in value]
    if field["kind"] == "integer":
        return int(value)
    return _round(value * field["scale"])


def _round(x):
    # shortest text that reads back within 1e-12 of the SI value's conversion
    return float("%.12g" % x)


def page_values(resolved):
    """[{id, label, ..., value}] for the fields this document has: `resolved`
    is the document with its built-ins expanded (see api.resolve)."""
    out = []
    for f in FIELDS:
        d = BY_ID[f[0]]
        v = lookup(resolved, d["pointer"])
        if v is None:
            continue
        out.append(dict(d, value=_to_page(d, v)))
    return out


def parse(field, text):
    """The SI value of what the user typed (str), or FieldError."""
    items = [s.strip() for s in str(text).replace(";", ",").split(",")]
    items = [s for s in items if s]
    if not items:
        raise FieldError(field, "expected a number, got nothing")
    if field["kind"] != "list" and len(items) != 1:
        raise FieldError(field, "expected one number, got %r" % text)
    vals = []
    for s in items:
        try:
            v = float(s)
        except ValueError:
            raise FieldError(field, "expected a number, got %r" % s) from None
        if not math.isfinite(v):
            raise FieldError(field, "expected a finite number, got %r" % s)
        vals.append(v / field["scale"])
    if field["kind"] == "integer":
        if vals[0] != int(vals[0]):
            raise FieldError(field, "expected an integer, got %r" % text)
        return int(vals[0])
    if field["kind"] == "list":
        return vals if len(vals) > 1 or field["id"] == "ratios" else vals[0]
    return vals[0]


def apply_edit(document, field_id, text):
    """A copy of `document` with one field set to what the user typed; a
    component given as a built-in name becomes {"builtin": NAME, key: value}
    (the library's merge patch), so the saved file stays what the CLI reads."""
    if field_id not in BY_ID:
        raise KeyError(field_id)
    field = BY_ID[field_id]
    value = parse(field, text)
    doc = json.loads(json.dumps(document))
    parts = _parts(field["pointer"])
    node = doc
    for p in parts[:-1]:
        child = node.get(p)
        if isinstance(child, str):
            child = {"builtin": child}
        elif not isinstance(child, dict):
            child = {}
        node[p] = child
        node = child
    node[parts[-1]] = value
    return doc
