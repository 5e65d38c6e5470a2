"""A whole powertrain built from one JSON vehicle file, its quasi-static
operating point, and its dynamic performance (paper 000): top speed,
gradeability, acceleration time, curves, matching and the targets check.

Speeds in m/s, grades as fractions (tan(alpha)), forces in N; drive modes
are "electric", "engine" or "hybrid".
"""
import ctypes
import json
import os

from ._arrays import to_result
from ._native import (call_text, check as _check, lib, BatteryHandle, EngineHandle, GearboxHandle, MotorHandle,
                      VehicleHandle)
from ._params import family
from .core import Component
from .results import OP_REASONS, Curve, TargetsCheck, TractiveForce

# from the library's tables (powertrain/param.h)
ARCHITECTURES = {v: k for k, v in family("architecture").ids.items()}
MODES = family("drive_mode").ids
CHANNELS = ["wheel_speed", "wheel_torque", "engine_speed", "engine_torque", "fuel_rate", "motor_speed",
            "motor_torque", "motor_power", "generator_power", "battery_power", "brake_torque", "clutch_loss",
            "engine_on", "mode", "infeasible"]
CURVES = family("perf_curve").ids
MATCH_ITEMS = family("perf_match").names
IGNORE_ADHESION = 1


def _mode(mode):
    try:
        return MODES[mode]
    except KeyError:
        raise ValueError("unknown drive mode %r (expected one of %s)" % (mode, ", ".join(MODES))) from None


def _limit(code):
    return lib.pt_perf_limit_name(code).decode()


def _flags(ignore_adhesion):
    return IGNORE_ADHESION if ignore_adhesion else 0


class Powertrain(Component):
    """An immutable powertrain ("type": "powertrain"): from_json (str, bytes
    or dict), from_file, to_json."""

    _prefix = "pt_powertrain"
    _free = staticmethod(lib.pt_powertrain_free)

    @classmethod
    def open(cls, what, base_dir=None):
        """What a user names, by the library's one rule (pt_powertrain_open):
        a dict or text starting with "{" is a document, else an existing file
        (relative to base_dir when given), else a built-in name. A spec sheet
        ("type": "spec_sheet") builds its powertrain."""
        if isinstance(what, dict):
            what = json.dumps(what)
        if isinstance(what, bytes):
            what = what.decode()
        return cls._from_constructor(lib.pt_powertrain_open, os.fsencode(str(what)),
                                     None if base_dir is None else os.fsencode(str(base_dir)))

    def components(self):
        """{"vehicle", "engine", "motor", "battery", "gearbox"}: the components
        as objects borrowed from this powertrain (None where it has none)."""
        from .battery import Battery
        from .driveline import Gearbox
        from .engine import Engine
        from .motor import Motor
        from .vehicle import Vehicle
        ptrs = [VehicleHandle(), EngineHandle(), MotorHandle(), BatteryHandle(), GearboxHandle()]
        _check(lib.pt_powertrain_components(*[ctypes.byref(x) for x in ptrs], self._h))
        kinds = (("vehicle", Vehicle), ("engine", Engine), ("motor", Motor), ("battery", Battery),
                 ("gearbox", Gearbox))
        return {name: (cls._borrow(x, self) if x.value else None)
                for (name, cls), x in zip(kinds, ptrs)}

    def info(self):
        """{"architecture": ..., "gears": n, "modes": [the drive modes it can run]}."""
        arch, gears = ctypes.c_int32(), ctypes.c_int32()
        _check(lib.pt_powertrain_info(ctypes.byref(arch), ctypes.byref(gears), self._h))
        modes = []
        for name, m in MODES.items():
            a = ctypes.c_int32()
            _check(lib.pt_powertrain_has_mode(ctypes.byref(a), self._h, m))
            if a.value:
                modes.append(name)
        return {"architecture": ARCHITECTURES[arch.value], "gears": gears.value, "modes": modes}

    def operating_point(self, speed, accel=0.0, grade=0.0, gear=1, control=1.0):
        """The quasi-static operating point as a dict of channels (SI)."""
        out = (ctypes.c_double * len(CHANNELS))()
        _check(lib.pt_powertrain_operating_point(out, len(CHANNELS), self._h, float(speed), float(accel),
                                                 float(grade), int(gear), float(control)))
        d = dict(zip(CHANNELS, list(out)))
        for k in ("engine_on", "mode", "infeasible"):
            d[k] = int(d[k])
        return d

    def max_tractive_force(self, mode, gear, speed):
        """TractiveForce(force_n, limit) at full load in a drive mode and gear; limit names what bounds
        it: "full_load" (the sources' full-load torque) or the speed limit reached beyond
        the top speed ("engine_speed_limit", "motor_speed_limit": pt_op_reason)."""
        f, lim = ctypes.c_double(), ctypes.c_int32()
        _check(lib.pt_powertrain_max_tractive_force(ctypes.byref(f), ctypes.byref(lim), self._h, _mode(mode),
                                                    int(gear), float(speed)))
        return TractiveForce(f.value, "full_load" if lim.value == 0 else OP_REASONS[lim.value])

    # ---- performance (perf.h) -------------------------------------------------

    def top_speed(self, mode):
        """{"speed_m_s", "speed_kmh", "gear", "limit"}."""
        v, g, lim = ctypes.c_double(), ctypes.c_int32(), ctypes.c_int32()
        _check(lib.pt_perf_top_speed(ctypes.byref(v), ctypes.byref(g), ctypes.byref(lim), self._h, _mode(mode)))
        return {"speed_m_s": v.value, "speed_kmh": v.value * 3.6, "gear": g.value, "limit": _limit(lim.value)}

    @staticmethod
    def _grade(gr, ang, lim):
        none = lim == 0
        return {"grade": None if none else gr, "grade_pct": None if none else 100.0 * gr,
                "angle_deg": ang * 57.29577951308232, "limit": _limit(lim)}

    def grade_at(self, mode, speed, gear=0, ignore_adhesion=False):
        """Steepest steady grade at a speed (gear 0: best): {"grade", "grade_pct", "angle_deg", "gear", "limit"};
        grade None when nothing bounds it."""
        gr, ang, g, lim = ctypes.c_double(), ctypes.c_double(), ctypes.c_int32(), ctypes.c_int32()
        _check(lib.pt_perf_grade_at(ctypes.byref(gr), ctypes.byref(ang), ctypes.byref(g), ctypes.byref(lim), self._h,
                                    _mode(mode), float(speed), int(gear), _flags(ignore_adhesion)))
        d = self._grade(gr.value, ang.value, lim.value)
        d["gear"] = g.value
        return d

    def max_grade(self, mode, ignore_adhesion=False):
        """Maximum gradeability over speeds and gears, with its speed and gear."""
        gr, ang, v, g, lim = ctypes.c_double(), ctypes.c_double(), ctypes.c_double(), ctypes.c_int32(), ctypes.c_int32()
        _check(lib.pt_perf_max_grade(ctypes.byref(gr), ctypes.byref(ang), ctypes.byref(v), ctypes.byref(g),
                                     ctypes.byref(lim), self._h, _mode(mode), _flags(ignore_adhesion)))
        d = self._grade(gr.value, ang.value, lim.value)
        d.update({"speed_m_s": v.value, "gear": g.value})
        return d

    def accel_time(self, mode, from_kmh=0.0, to_kmh=100.0, shift_time=0.0, ignore_adhesion=False):
        """Full-load acceleration: {"time_s", "distance_m", "shift_speeds_m_s"}."""
        t, x, n = ctypes.c_double(), ctypes.c_double(), ctypes.c_size_t()
        shifts = (ctypes.c_double * 128)()
        _check(lib.pt_perf_accel_time(ctypes.byref(t), ctypes.byref(x), shifts, 128, ctypes.byref(n), self._h,
                                      _mode(mode), from_kmh / 3.6, to_kmh / 3.6, float(shift_time),
                                      _flags(ignore_adhesion)))
        return {"time_s": t.value, "distance_m": x.value, "shift_speeds_m_s": list(shifts[:n.value])}

    def equivalent_mass(self, mode, gear):
        m = ctypes.c_double()
        _check(lib.pt_perf_equivalent_mass(ctypes.byref(m), self._h, _mode(mode), int(gear)))
        return m.value

    def curve(self, mode, kind, gear=0, points=101, ignore_adhesion=False):
        """Curve(speed_m_s, value) arrays of a curve: "tractive_force", "road_load",
        "dynamic_factor", "acceleration" or "grade_angle" (degrees); gear 0 is the best gear.
        Each gear has its own speed axis (up to that gear's speed limit)."""
        if kind not in CURVES:
            raise ValueError("unknown curve %r (expected one of %s)" % (kind, ", ".join(CURVES)))
        sp, val = (ctypes.c_double * points)(), (ctypes.c_double * points)()
        _check(lib.pt_perf_curve(sp, val, points, None, self._h, _mode(mode), CURVES[kind], int(gear), int(points),
                                 _flags(ignore_adhesion)))
        return Curve(to_result(sp), to_result(val))

    def match(self):
        """Paper 000's component matching against the file's targets, as a dict."""
        out = (ctypes.c_double * len(MATCH_ITEMS))()
        _check(lib.pt_perf_match(out, len(MATCH_ITEMS), self._h))
        return dict(zip(MATCH_ITEMS, list(out)))

    def performance(self, mode=None, ignore_adhesion=False):
        """The whole report (every mode, or one) as a dict: see docs/json.md "Performance report"."""
        fail = ctypes.c_int32()
        text = call_text(lambda buf, cap, needed: lib.pt_perf_report_json(
            buf, cap, needed, ctypes.byref(fail), self._h, -1 if mode is None else _mode(mode),
            _flags(ignore_adhesion)))
        return json.loads(text)

    def check_targets(self, ignore_adhesion=False):
        """TargetsCheck(failures, text): one line per condition of the targets check."""
        fail = ctypes.c_int32()
        text = call_text(lambda buf, cap, needed: lib.pt_perf_check_text(
            buf, cap, needed, ctypes.byref(fail), self._h, _flags(ignore_adhesion)))
        return TargetsCheck(fail.value, text)
