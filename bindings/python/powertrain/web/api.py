"""What the workbench's page asks for, computed by the library: every
figure comes from the C library through the Python bindings (the
performance report is pt_perf_report_json, the same text as `powertrain perf
--json`); this module only shapes it for the charts. Each function takes the
decoded JSON body of a request (a dict) and returns a dict; a request the
page should not have sent raises BadRequest (HTTP 400), a document or run the
library refuses raises Refused (HTTP 422) with the library's own message.
"""
import json
import math
import time

from .. import BackwardSimulation, Cycle, Powertrain, PowertrainDP, PowertrainError, Sim, builtin_text, builtins
from .. import last_warnings
from ..dpmodel import MODES as OP_MODES  # names of the pt_op_mode codes
from . import fields

MODES = ("electric", "engine", "hybrid")
CURVES = ("tractive_force", "road_load", "dynamic_factor", "acceleration", "grade_angle")
CURVE_POINTS = 101
RPM = fields.RPM


class BadRequest(ValueError):
    """The request itself is malformed (HTTP 400)."""


class Refused(ValueError):
    """The library (or a field's parser) refused the document (HTTP 422)."""

    def __init__(self, message, status="", pointer=None, document=None):
        super().__init__(message)
        self.status = status
        self.pointer = pointer
        self.document = document

    def body(self):
        out = {"error": str(self), "status": self.status, "pointer": self.pointer}
        if self.document is not None:
            out["document"] = self.document
        return out


def _pointer_of(message):
    """The JSON pointer a library message starts with ("/vehicle/mass_kg: ...")."""
    head = message.split(":", 1)[0].strip()
    return head if head.startswith("/") and " " not in head else None


def _refused(err, document=None):
    if isinstance(err, PowertrainError):
        return Refused(err.message, err.status, _pointer_of(err.message), document)
    return Refused(str(err), "", getattr(err, "pointer", None), document)


def _first_non_finite(x, where=""):
    """The path of the first NaN or infinity in a result, or None."""
    if isinstance(x, float):
        return None if math.isfinite(x) else where or "/"
    if isinstance(x, dict):
        items = x.items()
    elif isinstance(x, (list, tuple)):
        items = enumerate(x)
    else:
        return None
    for k, v in items:
        found = _first_non_finite(v, "%s/%s" % (where, k))
        if found:
            return found
    return None


def non_finite(result, document=None):
    """Refused for a result holding a NaN or an infinity (the server calls it
    when the JSON encoder refuses one): the library accepted a document far
    outside any physical range (e.g. a coupler ratio of 1e308) and returned a
    non-finite figure with PT_OK, a library finding; reported, never drawn."""
    return Refused("the library accepted this document but returned a non-finite value at %s: an input is "
                   "far outside a physical range" % _first_non_finite(result), "non-finite result", None, document)


def _get(body, key, kind, default=None):
    if key not in body:
        if default is not None:
            return default
        raise BadRequest("missing key %r" % key)
    v = body[key]
    if not isinstance(v, kind):
        raise BadRequest("%r: expected %s" % (key, kind.__name__ if isinstance(kind, type) else "another type"))
    return v


def build(document):
    """The Powertrain of a document (a dict), or Refused with the library's message."""
    try:
        return Powertrain.from_json(json.dumps(document))
    except PowertrainError as e:
        raise _refused(e, document) from None


def resolve(pt):
    """The document with its built-ins expanded (pt_powertrain_to_json), and the
    engine's rated power where the "scale" field of the page reads it."""
    resolved = json.loads(pt.to_json())
    engine = pt.components()["engine"]
    if engine is not None and isinstance(resolved.get("engine"), dict):
        resolved["engine"]["scale"] = {"power_w": engine.rated_power()[0]}
    return resolved


def _curve_set(pt, mode, gears, ignore_adhesion):
    """Per curve kind, one (gear, speeds km/h, values) per gear (gear 0 for the
    road load, which no gear changes); the page aligns the gears' speeds.
    "adhesion": the adhesion-limited force on a level road (pt_vehicle_max_tractive_force),
    which bounds the acceleration and grade curves unless ignore_adhesion."""
    out = {}
    for kind in CURVES:
        per_gear = []
        for g in ([0] if kind == "road_load" else range(1, gears + 1)):
            sp, val = pt.curve(mode, kind, g, CURVE_POINTS, ignore_adhesion)
            if kind == "grade_angle":  # gradeability in % = 100 tan(alpha); 90 degrees: no bound (None)
                val = [100.0 * math.tan(math.radians(a)) if a < 90.0 else None for a in val]
            per_gear.append((g, [s * 3.6 for s in sp], list(val)))
        out[kind] = per_gear
    sp = [v / 3.6 for v in out["road_load"][0][1]]
    out["adhesion"] = [(0, [v * 3.6 for v in sp], list(pt.components()["vehicle"].max_tractive_force(sp, 0.0)))]
    return out


def _envelopes(pt, mode):
    """The full-load torque of the motor and engine the mode uses, over their speed range (rpm, N m)."""
    comps = pt.components()
    out = []
    motor, engine = comps["motor"], comps["engine"]
    if motor is not None and mode in ("electric", "hybrid"):
        wmax = motor.param("max_speed_rad_s")
        w = [wmax * i / 100 for i in range(101)]
        peak = motor.max_torque(w, "peak")
        rated = motor.max_torque(w, "continuous")
        out.append({"label": "motor peak", "rpm": [x * RPM for x in w], "torque_nm": list(peak)})
        out.append({"label": "motor continuous", "rpm": [x * RPM for x in w], "torque_nm": list(rated)})
    if engine is not None and mode in ("engine", "hybrid"):
        lim = engine.speed_limits()
        lo, hi = lim["stall"], lim["max"]
        w = [lo + (hi - lo) * i / 100 for i in range(101)]
        out.append({"label": "engine full load", "rpm": [x * RPM for x in w], "torque_nm": list(engine.max_torque(w))})
    return out


def analyse(body):
    """The whole window for one document and mode: the fields, the performance
    report of every mode (with the matching and the targets' checks), the
    curves of the chosen mode.
    With "edit": {"field": id, "value": text} the edit is applied first; the
    edited document is returned, also in the 422 when the library refuses it
    (a value that is not a number returns the document unchanged)."""
    document = _get(body, "document", dict)
    edit = body.get("edit")
    if edit is not None:
        if not isinstance(edit, dict) or not isinstance(edit.get("field"), str) or "value" not in edit:
            raise BadRequest("'edit': expected {\"field\": id, \"value\": text}")
        if edit["field"] not in fields.BY_ID:
            raise BadRequest("'edit': unknown field %r" % edit["field"])
        try:
            document = fields.apply_edit(document, edit["field"], edit["value"])
        except fields.FieldError as e:
            raise _refused(e, document) from None
    t0 = time.perf_counter()
    with build(document) as pt:
        warnings = last_warnings()
        info = pt.info()
        mode = body.get("mode")
        if mode not in info["modes"]:
            mode = info["modes"][-1] if info["modes"] else None
        ignore = body.get("ignore_adhesion", False)
        if not isinstance(ignore, bool):
            raise BadRequest("'ignore_adhesion': expected true or false")
        try:
            report = pt.performance(ignore_adhesion=ignore)  # = powertrain perf [--ignore-adhesion] --json
            curves = _curve_set(pt, mode, info["gears"], ignore) if mode else {}
            envelopes = _envelopes(pt, mode) if mode else []
            values = fields.page_values(resolve(pt))
        except PowertrainError as e:
            raise _refused(e, document) from None
    return {"document": document, "mode": mode, "ignore_adhesion": ignore, "info": info, "fields": values,
            "warnings": warnings,
            "report": report, "curves": curves, "envelopes": envelopes,
            "compute_ms": (time.perf_counter() - t0) * 1e3}


def catalogue(body):
    """The built-in vehicles and cycles a page can start from."""
    items = builtins()
    return {"vehicles": [b for b in items if b["kind"] == "powertrain"],
            "cycles": [b for b in items if b["kind"] == "cycle"],
            "fields": [dict(fields.BY_ID[f[0]]) for f in fields.FIELDS]}


def open_builtin(body):
    """A built-in vehicle's document (what `powertrain show NAME` prints)."""
    name = _get(body, "name", str)
    if name not in {b["name"] for b in builtins() if b["kind"] == "powertrain"}:
        raise BadRequest("'name': no built-in vehicle %r" % name)
    return {"name": name, "document": json.loads(builtin_text(name, "powertrain"))}


def _decimate(values, step):
    return [values[i] for i in range(0, len(values), step)]


def _engine_map(pt):
    """The engine's full-load curve and best-efficiency line (rpm, N m) for the operating-point chart."""
    engine = pt.components()["engine"]
    if engine is None:
        return None
    lim = engine.speed_limits()
    lo, hi = lim["stall"], lim["max"]
    w = [lo + (hi - lo) * i / 60 for i in range(61)]
    line = engine.optimal_line()
    return {"full_load": {"rpm": [x * RPM for x in w], "torque_nm": list(engine.max_torque(w))},
            "optimal": {"rpm": [x * RPM for x in line["speed_rad_s"]], "torque_nm": list(line["torque_nm"])},
            "efficiency_bands": _efficiency_bands(engine, lim["min_running"], hi)}


def _efficiency_bands(engine, lo, hi, speeds=36, loads=20, bands=6):
    """The engine's brake efficiency (pt_engine_efficiency) on a grid under its
    full-load curve, grouped into `bands` equal bands of whole percent: one
    scatter series per band, the page's stand-in for a contour map."""
    w = [lo + (hi - lo) * i / (speeds - 1) for i in range(speeds)]
    t_max = list(engine.max_torque(w))
    ws, ts = [], []
    for wi, tm in zip(w, t_max):
        for j in range(1, loads + 1):
            ws.append(wi)
            ts.append(tm * j / loads)
    eta = [100.0 * e for e in engine.efficiency(ws, ts)]
    e_lo, e_hi = math.floor(min(eta)), math.ceil(max(eta))
    width = max(1, math.ceil((e_hi - e_lo) / bands))
    out = []
    for b in range(bands):
        a = e_lo + b * width
        pts = [(x, t) for x, t, e in zip(ws, ts, eta) if a <= e < a + width or (b == bands - 1 and e >= a)]
        if pts:
            out.append({"label": "η %d–%d %%" % (a, a + width), "rpm": [x * RPM for x, _ in pts],
                        "torque_nm": [t for _, t in pts]})
    return out


def _cycle(body):
    name = _get(body, "cycle", str)
    if name not in {b["name"] for b in builtins() if b["kind"] == "cycle"}:
        raise BadRequest("'cycle': no built-in cycle %r" % name)
    return Cycle.builtin(name)


def cycle_run(body):
    """A drive cycle, backward (quasi-static, the rule-based strategy of the
    file's "control") or forward (dynamic, with the driver model): speed,
    SOC, cumulative fuel, operating mode and the engine's operating points."""
    document = _get(body, "document", dict)
    method = _get(body, "method", str, "backward")
    if method not in ("backward", "forward"):
        raise BadRequest("'method': expected \"backward\" or \"forward\"")
    t0 = time.perf_counter()
    with build(document) as pt, _cycle(body) as cyc:
        try:
            if method == "backward":
                with BackwardSimulation(pt) as b:
                    summary = b.run(cyc)
                    ch = {k: list(b.channel(k)) for k in ("time_s", "speed_m_s", "soc", "fuel_rate_g_s", "mode",
                                                         "engine_speed_rad_s", "engine_torque_nm", "engine_on")}
                dt = ch["time_s"][1] - ch["time_s"][0] if len(ch["time_s"]) > 1 else 1.0
                fuel, acc = [], 0.0
                for r in ch["fuel_rate_g_s"]:
                    acc += r * dt  # the step's fuel: rate x step, as the backward model sums it
                    fuel.append(acc)
                series = {"time_s": ch["time_s"], "speed_kmh": [v * 3.6 for v in ch["speed_m_s"]],
                          "soc": ch["soc"], "fuel_g": fuel, "mode": ch["mode"]}
                on = ch["engine_on"]
                points = {"rpm": [w * RPM for w, e in zip(ch["engine_speed_rad_s"], on) if e],
                          "torque_nm": [t for t, e in zip(ch["engine_torque_nm"], on) if e]}
            else:
                with Sim(pt) as s:
                    s.setup()
                    # one row per second of the cycle (the step is the sim's dt_s)
                    out = s.run_cycle(cyc, decimation=max(1, round(1.0 / s.get_param("dt_s"))))
                summary = {k: v for k, v in out.items() if k != "series"}
                se = out["series"]
                series = {"time_s": list(se["time_s"]), "speed_kmh": [v * 3.6 for v in se["speed_m_s"]],
                          "target_kmh": [v * 3.6 for v in se["target_speed_m_s"]], "soc": list(se["soc"]),
                          "fuel_g": list(se["fuel_used_g"]), "mode": list(se["mode"])}
                on = se["engine_on"]
                points = {"rpm": [w * RPM for w, e in zip(se["engine_speed_rad_s"], on) if e],
                          "torque_nm": [t for t, e in zip(se["engine_torque_nm"], on) if e]}
            emap = _engine_map(pt)
        except PowertrainError as e:
            raise _refused(e) from None
    return {"method": method, "mode_names": OP_MODES, "summary": summary, "series": series,
            "engine_points": points, "engine_map": emap, "compute_ms": (time.perf_counter() - t0) * 1e3}


def dp_run(body):
    """Dynamic programming over the SOC (paper 002 eq. 14-17) against the
    rule-based strategy (the backward run) on the same cycle, from the same
    initial SOC: both SOC trajectories and the fuel saved."""
    document = _get(body, "document", dict)
    t0 = time.perf_counter()
    with build(document) as pt, _cycle(body) as cyc:
        try:
            with BackwardSimulation(pt) as b:
                rules = b.run(cyc)
                t_rules = list(b.channel("time_s"))
                soc_rules = list(b.channel("soc"))
            with PowertrainDP(pt, cyc, soc_initial=rules["soc_initial"]) as m:
                dp = m.solve()
        except PowertrainError as e:
            raise _refused(e) from None
        n, dt = len(dp["soc"]), cyc.dt_s
    return {"rules": {"fuel_g": rules["fuel_g"], "fuel_corrected_g": rules["fuel_corrected_g"],
                      "soc_initial": rules["soc_initial"], "soc_final": rules["soc_final"],
                      "time_s": t_rules, "soc": soc_rules},
            "dp": {"fuel_g": dp["fuel_g"], "fuel_corrected_g": dp["fuel_corrected_g"], "soc_final": dp["soc_final"],
                   "solve_time_s": dp["solve_time_s"], "time_s": [i * dt for i in range(n)], "soc": list(dp["soc"]),
                   "modes": dp["modes"]},
            "saved_g": rules["fuel_corrected_g"] - dp["fuel_corrected_g"],
            "compute_ms": (time.perf_counter() - t0) * 1e3}


ROUTES = {"/api/catalogue": catalogue, "/api/open": open_builtin, "/api/analyse": analyse,
          "/api/cycle": cycle_run, "/api/dp": dp_run}
