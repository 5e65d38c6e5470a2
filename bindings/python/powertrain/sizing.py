"""Component sizing by the hybridization factor (paper 002; pt_sizing):
scaled configurations of a base powertrain at constant total power, each
solved by the built-in DP, on the whole cycle or on a terrain segment, and
the parameter sensitivity. Every function returns plain dicts.

    import powertrain.sizing as sizing
    r = sizing.study("examples/studies/paper002_hf.json", threads=2)   # the whole study document
    print(r["sweeps"][0]["optimum_hf"])
    s = sizing.sweep("examples/vehicles/paper002_hetv.json", "examples/cycles/paper002_hetv.csv",
                     [1.0, 0.75, 0.5], soc_initial=0.65)
    c = sizing.configuration("examples/vehicles/paper002_hetv.json", "UDDS", 0.8)   # no DP
    print(c["hf"], c["engine_power_w"] + c["motor_power_w"])

A point dict has the keys of FIELDS (flags as an int, plus "flag_names"
and "mode_steps"); fuel_g, fuel_l_per_100km and soc_final are None where the
DP is infeasible. The sweep also runs on any executor through
powertrain.sweep.run with tasks {"kind": "dp", ...} (see dp_task()).
"""
import ctypes
import json
import math

from ._native import PROGRESS_FN, CallbackGuard, call_text, check as _check, doubles, lib, SizingHandle
from .core import _Handle
from ._params import family
from .dpmodel import _new_on

# from the library's tables (powertrain/param.h): parameters, the values of a
# point (their count and where the mode steps are) and the sensitivity's parameters
PARAMS = family("sizing_param").ids
_FIELDS = family("sizing_field")
_MODE_PREFIX = "mode_steps_"
FIELDS = [n for n in _FIELDS.names if not n.startswith(_MODE_PREFIX) and n != "candidate"]
MODES = [n[len(_MODE_PREFIX):] for n in _FIELDS.names if n.startswith(_MODE_PREFIX)]
COUNT = _FIELDS.count
FLAGS = {1: "dp_infeasible", 2: "top_speed", 4: "gradeability", 8: "targets"}
PARAMETERS = family("sizing_sensitivity").ids
_INTS = {"flags", "dp_status", "infeasible_stage", "infeasible_reason"}


class Sizing(_Handle):
    """A sizing study of a base powertrain (path, JSON text or an object with
    a handle) on a cycle (Cycle, built-in name or file); keyword arguments
    are parameters (total_power_w, soc_points, split_points, soc_initial, threads)."""

    _free = staticmethod(lib.pt_sizing_free)

    def __init__(self, vehicle, cycle, **params):
        _new_on(self, lib.pt_sizing_new, vehicle, cycle)
        self.set(**params)

    def set(self, **params):
        for name, value in params.items():
            if name not in PARAMS:
                raise KeyError("unknown parameter %r (known: %s)" % (name, ", ".join(sorted(PARAMS))))
            _check(lib.pt_sizing_set_param(self._h, PARAMS[name], math.nan if value is None else float(value)))
        return self

    def get(self, name):
        v = ctypes.c_double()
        _check(lib.pt_sizing_get_param(ctypes.byref(v), self._h, PARAMS[name]))
        return v.value

    def configuration(self, displacement_factor, motor_torque_factor=None):
        buf = (ctypes.c_double * COUNT)()
        mf = math.nan if motor_torque_factor is None else float(motor_torque_factor)
        _check(lib.pt_sizing_configuration(buf, COUNT, self._h, float(displacement_factor), mf))
        return _point(list(buf), dp=False)

    def sweep(self, factors, terrain=-1):
        xs = doubles(factors)
        _check(lib.pt_sizing_sweep(self._h, xs, len(xs), int(terrain)))
        pts = []
        for i in range(lib.pt_sizing_point_count(self._h)):
            buf = (ctypes.c_double * COUNT)()
            _check(lib.pt_sizing_point(buf, COUNT, self._h, i))
            pts.append(_point(list(buf)))
        best = ctypes.c_size_t()
        code = lib.pt_sizing_optimum(ctypes.byref(best), self._h)
        opt = best.value if code == 0 else None
        return {"terrain": int(terrain), "points": pts, "optimum": opt,
                "optimum_hf": pts[opt]["hf"] if opt is not None else None}

    def sensitivity(self, parameter, changes, displacement_factor):
        cs = doubles(changes)
        n = len(cs)
        out = (ctypes.c_double * n)()
        ok = (ctypes.c_int32 * n)()
        avg = ctypes.c_double()
        which = PARAMETERS[parameter] if isinstance(parameter, str) else int(parameter)
        _check(lib.pt_sizing_sensitivity(out, ok, ctypes.byref(avg), self._h, which, cs, n,
                                         float(displacement_factor)))
        return {"parameter": parameter, "displacement_factor": float(displacement_factor), "changes": list(changes),
                "fuel_change": [out[i] if ok[i] else None for i in range(n)],
                "average_percent_per_10_percent": avg.value}


def _point(v, dp=True):
    d = {}
    for k in FIELDS:
        i = _FIELDS.ids[k]
        d[k] = int(v[i]) if k in _INTS else v[i]
    if d["flags"] & 1 or not dp:  # no DP result: no fuel
        for k in ("fuel_g", "fuel_l_per_100km", "soc_final"):
            d[k] = None
    d["flag_names"] = [name for bit, name in sorted(FLAGS.items()) if d["flags"] & bit]
    d["mode_steps"] = {m: int(v[_FIELDS.ids[_MODE_PREFIX + m]]) for m in MODES}
    d["candidate"] = v[_FIELDS.ids["candidate"]] == 1.0
    return d


def configuration(vehicle, cycle, displacement_factor, motor_torque_factor=None, **params):
    """The scaled configuration at a displacement factor (no DP): HF, powers, capacity, ..."""
    with Sizing(vehicle, cycle, **params) as s:
        return s.configuration(displacement_factor, motor_torque_factor)


def sweep(vehicle, cycle, factors, terrain=-1, **params):
    """The DP of each configuration (displacement factors), the optimum index and HF."""
    with Sizing(vehicle, cycle, **params) as s:
        return s.sweep(factors, terrain)


def sensitivity(vehicle, cycle, parameter, changes, displacement_factor, **params):
    """Relative fuel change for each relative change of a parameter, and the average per 10 %."""
    with Sizing(vehicle, cycle, **params) as s:
        return s.sensitivity(parameter, changes, displacement_factor)


class _Study(_Handle):
    _free = staticmethod(lib.pt_sizing_free)


def study(document, threads=None, progress=None):
    """Run a study document (a path, or JSON text starting with '{') and return its report as a dict.
    `progress(done, total)` is called as configurations complete (over the whole study); returning
    True cancels (CancelledError); an exception raised in it propagates as itself."""
    out = SizingHandle()
    text = str(document)
    if text.lstrip().startswith("{"):
        raw = text.encode()
        _check(lib.pt_sizing_new_from_json(ctypes.byref(out), raw, len(raw)))
    else:
        _check(lib.pt_sizing_new_from_file(ctypes.byref(out), text.encode()))
    with _Study(out) as s:
        if threads is not None:
            _check(lib.pt_sizing_set_param(s._h, PARAMS["threads"], float(threads)))
        guard = CallbackGuard()
        pcb = PROGRESS_FN(guard.wrap(lambda done, total, _ud: int(bool(progress(done, total))))) if progress else PROGRESS_FN()
        _check(lib.pt_sizing_set_progress(s._h, pcb, None))
        needed = ctypes.c_size_t(0)
        code = lib.pt_sizing_study_json(None, 0, ctypes.byref(needed), s._h)  # runs the study
        guard.check(0 if code == -7 else code)  # PT_E_BUFFER_TOO_SMALL: it ran, the report is ready
        return json.loads(call_text(lib.pt_sizing_study_json, s._h))


def dp_task(vehicle, cycle, displacement_factor, terrain=-1, **params):
    """A task for powertrain.sweep.run: one configuration's DP (vehicle as JSON
    text or a path the workers can read, cycle a built-in name or a path)."""
    return {"kind": "dp", "vehicle": str(vehicle), "cycle": str(cycle), "displacement_factor": float(displacement_factor),
            "terrain": int(terrain), "params": dict(params)}


def run_task(task):
    """Run a {"kind": "dp"} task in this process: the point dict."""
    r = sweep(task["vehicle"], task["cycle"], [task["displacement_factor"]], task.get("terrain", -1),
              **task.get("params", {}))
    return r["points"][0]
