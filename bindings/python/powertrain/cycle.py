"""Drive cycles: speed over time on a uniform grid (see include/powertrain/cycle.h).

    wltc = powertrain.Cycle.builtin("WLTC_3b")
    print(wltc.duration_s, wltc.distance_m / 1000)
    three = wltc.repeat(3)                     # charge-depleting test
    mine = powertrain.Cycle.from_csv("time_s,speed_kmh\\n0,0\\n10,36\\n20,0\\n")
"""
import ctypes
import os

from ._arrays import to_result
from ._native import call_text, check as _check, doubles, lib, CycleHandle
from ._params import family
from .core import _Handle
from .results import CycleSample, CycleStep, Table
from ._errors import NotFoundError

# pt_cycle_figure_id and pt_cycle_column_id by name, from the library's tables
_FIGURES = family("cycle_figure").ids
_COLUMNS = family("cycle_column").ids


def _figure(name):
    def get(self):
        out = ctypes.c_double()
        _check(lib.pt_cycle_figure(ctypes.byref(out), self._h, _FIGURES[name]))
        return int(out.value) if name == "stops" else out.value
    get.__name__ = name
    return property(get, doc="pt_cycle_figure(%s)" % name)


class Cycle(_Handle):
    """A drive cycle. Build with builtin(), from_csv(), from_file(), from_json(),
    from_arrays(), constant() or concat(); immutable afterwards."""

    _free = staticmethod(lib.pt_cycle_free)

    @classmethod
    def _wrap(cls, out):
        obj = cls.__new__(cls)
        _Handle.__init__(obj, out)
        return obj

    @classmethod
    def open(cls, what, base_dir=None):
        """What a user names, by the library's one rule (pt_cycle_open): text
        starting with "{" is a JSON document, else an existing file (CSV or
        JSON, relative to base_dir when given), else a built-in name."""
        if isinstance(what, bytes):
            what = what.decode()
        out = CycleHandle()
        _check(lib.pt_cycle_open(ctypes.byref(out), os.fsencode(str(what)),
                                 None if base_dir is None else os.fsencode(str(base_dir))))
        return cls._wrap(out)

    @classmethod
    def builtin(cls, name):
        """A built-in cycle: UDDS, FTP75, HWFET, US06, NEDC, WLTC_3b, JC08, CLTC_P."""
        out = CycleHandle()
        _check(lib.pt_cycle_new_builtin(ctypes.byref(out), name.encode()))
        return cls._wrap(out)

    @classmethod
    def from_csv(cls, text, source="csv", dt_s=0.0):
        """From CSV text (docs/cycles.md); `source` names it in messages; dt_s 0 = 1 s."""
        data = text.encode() if isinstance(text, str) else bytes(text)
        out = CycleHandle()
        _check(lib.pt_cycle_new_from_csv(ctypes.byref(out), data, len(data), source.encode(), float(dt_s)))
        return cls._wrap(out)

    @classmethod
    def from_json(cls, text):
        data = text.encode() if isinstance(text, str) else bytes(text)
        out = CycleHandle()
        _check(lib.pt_cycle_new_from_json(ctypes.byref(out), data, len(data)))
        return cls._wrap(out)

    @classmethod
    def from_file(cls, path, dt_s=None):
        """A .csv file (CSV, optional dt_s) or a JSON file."""
        out = CycleHandle()
        path = str(path)
        if path.lower().endswith(".csv"):
            _check(lib.pt_cycle_new_from_csv_file(ctypes.byref(out), path.encode(), float(dt_s or 0.0)))
        else:
            if dt_s is not None:
                raise ValueError("dt_s applies to CSV files; give \"dt_s\" in the JSON document")
            _check(lib.pt_cycle_new_from_file(ctypes.byref(out), path.encode()))
        return cls._wrap(out)

    @classmethod
    def from_arrays(cls, time_s, speed_m_s, grade=None, dt_s=0.0):
        """From sequences (lists or numpy arrays) of time (s), speed (m/s) and grade (fraction)."""
        t, v = doubles(time_s), doubles(speed_m_s)
        g = doubles(grade) if grade is not None else None
        if len(t) != len(v) or (g is not None and len(g) != len(t)):
            raise ValueError("time_s, speed_m_s and grade differ in length")
        out = CycleHandle()
        _check(lib.pt_cycle_new_from_arrays(ctypes.byref(out), t, v, g, len(t), float(dt_s)))
        return cls._wrap(out)

    @classmethod
    def constant(cls, speed_m_s, duration_s, dt_s=0.0):
        out = CycleHandle()
        _check(lib.pt_cycle_new_constant(ctypes.byref(out), float(speed_m_s), float(duration_s), float(dt_s)))
        return cls._wrap(out)

    @classmethod
    def concat(cls, parts, terrain=None):
        """Concatenate cycles; terrain: None or one id per part (-1 keeps the part's own)."""
        parts = list(parts)
        ptrs = (CycleHandle * len(parts))(*[p._h for p in parts])
        ids = None
        if terrain is not None:
            if len(terrain) != len(parts):
                raise ValueError("one terrain id per part")
            ids = (ctypes.c_int32 * len(parts))(*[int(x) for x in terrain])
        out = CycleHandle()
        _check(lib.pt_cycle_new_concat(ctypes.byref(out), ptrs, len(parts), ids))
        return cls._wrap(out)

    def repeat(self, count):
        out = CycleHandle()
        _check(lib.pt_cycle_new_repeat(ctypes.byref(out), self._h, int(count)))
        return Cycle._wrap(out)

    # ---- figures --------------------------------------------------------
    duration_s = _figure("duration_s")
    distance_m = _figure("distance_m")
    max_speed_m_s = _figure("max_speed_m_s")
    mean_speed_m_s = _figure("mean_speed_m_s")
    mean_moving_speed_m_s = _figure("mean_moving_speed_m_s")
    idle_share = _figure("idle_share")
    idle_time_s = _figure("idle_time_s")
    stops = _figure("stops")
    max_accel_m_s2 = _figure("max_accel_m_s2")
    max_decel_m_s2 = _figure("max_decel_m_s2")
    pke_m_s2 = _figure("pke_m_s2")
    dt_s = _figure("dt_s")
    start_s = _figure("start_s")

    @property
    def name(self):
        return lib.pt_cycle_name(self._h).decode()

    def __len__(self):
        return lib.pt_cycle_sample_count(self._h)

    def figures(self):
        """All figures as a dict."""
        return {k: getattr(self, k) for k in _FIGURES}

    # ---- arrays ---------------------------------------------------------
    def column(self, name):
        """A column as a numpy array (or list): per sample time_s, speed_m_s, grade,
        gear, turn_radius_m, terrain; per step mean_speed_m_s, accel_m_s2, mean_grade.
        Raises NotFoundError for an optional column the cycle lacks."""
        needed = ctypes.c_size_t(0)
        n = len(self)
        buf = (ctypes.c_double * n)()
        _check(lib.pt_cycle_column(buf, n, ctypes.byref(needed), self._h, _COLUMNS[name]))
        return to_result(buf[:needed.value] if needed.value != n else buf)

    def samples(self):
        """The per-sample columns the cycle has (time_s, speed_m_s, grade, and gear,
        turn_radius_m, terrain when given) as a Table (to_pandas())."""
        cols = {}
        for name in ("time_s", "speed_m_s", "grade", "gear", "turn_radius_m", "terrain"):
            try:
                cols[name] = self.column(name)
            except NotFoundError:
                pass
        return Table(cols)

    def to_pandas(self):
        """samples() as a pandas DataFrame."""
        return self.samples().to_pandas()

    @property
    def time_s(self):
        return self.column("time_s")

    @property
    def speed_m_s(self):
        return self.column("speed_m_s")

    @property
    def grade(self):
        return self.column("grade")

    @property
    def accel_m_s2(self):
        return self.column("accel_m_s2")

    @property
    def mean_speed_m_s(self):
        return self.column("mean_speed_m_s")

    def sample(self, k):
        """CycleSample(time_s, speed_m_s, grade) of sample k."""
        t, v, g = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_cycle_sample(ctypes.byref(t), ctypes.byref(v), ctypes.byref(g), self._h, int(k)))
        return CycleSample(t.value, v.value, g.value)

    def step(self, k):
        """CycleStep(speed_m_s, accel_m_s2, grade): the means over step k = [t_k, t_k+1]."""
        v, a, g = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_cycle_step(ctypes.byref(v), ctypes.byref(a), ctypes.byref(g), self._h, int(k)))
        return CycleStep(v.value, a.value, g.value)

    def speed_at(self, time_s):
        v = ctypes.c_double()
        _check(lib.pt_cycle_speed_at(ctypes.byref(v), self._h, float(time_s)))
        return v.value

    # ---- text -----------------------------------------------------------
    def to_json(self):
        return call_text(lib.pt_cycle_to_json, self._h)

    def to_csv(self):
        return call_text(lib.pt_cycle_to_csv, self._h)

    def describe(self):
        return call_text(lib.pt_cycle_describe, self._h)

    def __repr__(self):
        if self._closed or not self._ptr:
            return "<Cycle (closed)>"
        return "<Cycle %s>" % self.describe()
