"""Optimal energy management of a hybrid powertrain on a drive cycle by
dynamic programming with the library's own model (pt_dpmodel), and ECMS.

    import powertrain
    r = powertrain.optimal_dp("tests/data/powertrains/p2_simple.json", "UDDS",
                              soc_points=201, soc_min=0.4, soc_max=0.8)
    print(r["fuel_kg"], r["soc_final"], r["solve_time_s"])
    e = powertrain.ecms("tests/data/powertrains/p2_simple.json", "UDDS", soc_min=0.4, soc_max=0.8)

    with powertrain.PowertrainDP("p2.json", powertrain.Cycle.builtin("WLTC_3b"),
                                 soc_points=201, split_points=41, threads=2) as m:
        dp = m.solve(progress=lambda done, total: False)    # True cancels
        ec = m.ecms()                                       # the same stage tables
        print(100 * (ec["fuel_g"] - dp["fuel_g"]) / dp["fuel_g"], "% above DP")

Results are dicts: the figures (fuel_g, fuel_corrected_g: the fuel corrected
for the change of stored battery energy, soc_final, fuel_kg, solve_time_s,
precompute_time_s, memory_bytes, ...) and the trajectory as arrays (soc with
stages+1 values; split, gear, step_fuel_g, battery_current_a, control_index
and the operating-point channels under "channels", one value per step).
"""
import ctypes
import math

from ._arrays import to_result
from ._native import PROGRESS_FN, CallbackGuard, check as _check, lib, DpmodelHandle
from .core import _Handle
from .cycle import Cycle
from .powertrain_ import Powertrain
from ._params import family
from .results import OP_REASONS, Infeasibility, Table

# name -> id tables and names by id, from the library's tables (powertrain/param.h)
PARAMS = dict(family("dpmodel_param").ids, soc0=family("dpmodel_param").ids["soc_initial"])  # soc0: an alias
HANDLING = family("dp_handling").ids
FIGURES = family("dpmodel_figure").names
_INT_FIGURES = {"memory_bytes", "stages", "controls", "ecms_runs", "threads_used", "engine_starts", "gear_shifts",
                "dp_modes"}
SERIES = {k: v for k, v in family("dpmodel_series").ids.items() if k != "op"}
SERIES_OP = family("dpmodel_series").ids["op"]  # + an operating-point channel
CHANNELS = family("op_channel").names
MODES = family("op_mode").names
REASONS = OP_REASONS


def _powertrain(vehicle):
    """A powertrain handle owner from an object with a handle, or what
    Powertrain.open takes (a path, JSON text, a dict or a built-in name)."""
    return vehicle if hasattr(vehicle, "_h") else Powertrain.open(vehicle)


def _cycle(cycle):
    return cycle if hasattr(cycle, "_h") else Cycle.open(cycle)


def _new_on(obj, new, vehicle, cycle):
    """Make obj's C handle with new(out, powertrain, cycle) on the powertrain
    and cycle that `vehicle` and `cycle` name; the C object borrows both, so
    obj holds them (core._Handle), closing with it those made here."""
    p, c = _powertrain(vehicle), _cycle(cycle)
    out = new.argtypes[0]._type_()  # the handle class the constructor declares
    _check(new(ctypes.byref(out), p._h, c._h))
    _Handle.__init__(obj, out)
    obj._powertrain = obj._hold(p, p is not vehicle)
    obj._cycle = obj._hold(c, c is not cycle)


class PowertrainDP(_Handle):
    """The DP problem of a powertrain (a path, JSON text or an object with a
    handle) on a cycle (a Cycle, a built-in name or a file); keyword
    arguments set parameters (see set())."""

    _free = staticmethod(lib.pt_dpmodel_free)

    def __init__(self, vehicle, cycle, **params):
        _new_on(self, lib.pt_dpmodel_new, vehicle, cycle)
        self._keep = None
        self.set(**params)

    def set(self, **params):
        """Parameters by name: soc_points, soc_min, soc_max, soc_initial (soc0),
        final_min, final_max, final_tolerance, split_points, split_min,
        split_max, gear (0 all gears, k fixed, -1 preselected), gear_equivalence,
        threads, infeasible_handling,
        ecms_tolerance, ecms_s_max, ecms_feedback, start_fuel_g, shift_cost_g,
        engine_initial, memory_limit, soc_correction_eff (the efficiency of
        fuel_corrected_g; default the run's mean engine efficiency). None
        restores a default."""
        for name, value in params.items():
            if name not in PARAMS:
                raise KeyError("unknown parameter %r (known: %s)" % (name, ", ".join(sorted(PARAMS))))
            if name == "infeasible_handling" and isinstance(value, str):
                value = HANDLING[value]
            _check(lib.pt_dpmodel_set_param(self._h, PARAMS[name], math.nan if value is None else float(value)))
        return self

    def get(self, name):
        v = ctypes.c_double()
        _check(lib.pt_dpmodel_get_param(ctypes.byref(v), self._h, PARAMS[name]))
        return v.value

    def _progress(self, progress):
        """Set the progress callback of one run; returns its CallbackGuard."""
        guard = CallbackGuard()
        pcb = (PROGRESS_FN(guard.wrap(lambda done, total, _ud: int(bool(progress(done, total)))))
               if progress else PROGRESS_FN())
        _check(lib.pt_dpmodel_set_progress(self._h, pcb, None))
        self._keep = pcb  # only once set: a refused call leaves that of a running solve
        return guard

    def solve(self, progress=None):
        """Dynamic programming; `progress(done, total)` returning True cancels,
        an exception raised in it cancels and propagates."""
        guard = self._progress(progress)
        with self._calling_back() as h:
            guard.check(lib.pt_dpmodel_solve(h))
        return self.result("dp")

    def ecms(self, s=None, progress=None):
        """ECMS: s found for charge-sustaining operation (None), or given."""
        guard = self._progress(progress)
        out = ctypes.c_double()
        with self._calling_back() as h:
            guard.check(lib.pt_dpmodel_ecms(ctypes.byref(out), h, math.nan if s is None else float(s)))
        return self.result("ecms")

    def _series(self, which, n):
        buf = (ctypes.c_double * n)()
        needed = ctypes.c_size_t()
        _check(lib.pt_dpmodel_series(buf, n, ctypes.byref(needed), self._h, which))
        return to_result(buf)[:needed.value]

    def result(self, method=None):
        """The last run as a dict (see the module documentation)."""
        r = {} if method is None else {"method": method}
        v = ctypes.c_double()
        for i, name in enumerate(FIGURES):
            _check(lib.pt_dpmodel_figure(ctypes.byref(v), self._h, i))
            r[name] = int(v.value) if name in _INT_FIGURES else v.value
        n = r["stages"] + 1
        for name, which in SERIES.items():
            r[name] = self._series(which, n)
        r["channels"] = Table({name: self._series(SERIES_OP + c, n) for c, name in enumerate(CHANNELS)})
        r["modes"] = [MODES[int(m)] for m in r["channels"]["mode"]]
        return r

    def infeasibility(self):
        """Infeasibility(stage, reason): the stage and the reason's name of the last infeasible run."""
        st, rs = ctypes.c_int32(), ctypes.c_int32()
        _check(lib.pt_dpmodel_infeasibility(ctypes.byref(st), ctypes.byref(rs), self._h))
        reason = REASONS[rs.value] if 0 <= rs.value < len(REASONS) else str(rs.value)
        return Infeasibility(st.value, reason)


def optimal_dp(vehicle, cycle, progress=None, **params):
    """DP of `vehicle` on `cycle` (see PowertrainDP); returns the result dict."""
    with PowertrainDP(vehicle, cycle, **params) as m:
        return m.solve(progress)


def ecms(vehicle, cycle, s=None, **params):
    """ECMS of `vehicle` on `cycle` (s found by shooting when None)."""
    with PowertrainDP(vehicle, cycle, **params) as m:
        return m.ecms(s)
