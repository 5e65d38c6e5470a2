"""The vehicle body: road load, tractive force and power demand, adhesion
limit, dynamic factor, and the track forces of a tracked vehicle.

Speeds in m/s, accelerations in m/s^2, grades as fractions (tan(alpha)),
forces in N, power in W. Each query takes numbers (and returns numbers) or
sequences / numpy arrays (and returns arrays); scalars broadcast against
sequences.
"""
import ctypes
import math

from ._arrays import to_result
from ._native import call_text, check as _check, doubles, lib
from .core import Component

_BODIES = {0: "wheeled", 1: "tracked"}


def _is_num(x):
    return isinstance(x, (int, float))


def _length(*values):
    n = None
    for v in values:
        if v is not None and not _is_num(v):
            m = len(v)
            if n is not None and m != n:
                raise ValueError("array arguments differ in length (%d and %d)" % (n, m))
            n = m
    return n


def _arr(v, n):
    if v is None:
        return None
    if _is_num(v):
        return (ctypes.c_double * n)(*([float(v)] * n))
    return doubles(v)


class Vehicle(Component):
    """An immutable vehicle body built from a JSON document ("type": "vehicle")."""

    _prefix = "pt_vehicle"
    _free = staticmethod(lib.pt_vehicle_free)

    @property
    def body(self):
        """"wheeled" or "tracked"."""
        b = ctypes.c_int32()
        _check(lib.pt_vehicle_get_body(ctypes.byref(b), self._h))
        return _BODIES[b.value]

    def param(self, name):
        """A numeric parameter: "mass_kg", "equivalent_mass_kg", "drive_radius_m", "grade", ..."""
        x = ctypes.c_double()
        _check(lib.pt_vehicle_param(ctypes.byref(x), self._h, name.encode()))
        return x.value

    def equivalent_mass(self, extra_inertia_kg_m2=0.0):
        """m_eq + extra / r^2, the extra inertia reflected to the wheel axle."""
        x = ctypes.c_double()
        _check(lib.pt_vehicle_equivalent_mass(ctypes.byref(x), self._h, float(extra_inertia_kg_m2)))
        return x.value

    def forces(self, speed, accel=0.0, grade=None):
        """Dict of "roll", "aero", "grade" and "inertia" forces."""
        n = _length(speed, accel, grade)
        if n is None:
            out = [ctypes.c_double() for _ in range(4)]
            g = self.param("grade") if grade is None else float(grade)
            _check(lib.pt_vehicle_forces(*[ctypes.byref(o) for o in out], self._h, float(speed), float(accel), g))
            vals = [o.value for o in out]
        else:
            out = [(ctypes.c_double * n)() for _ in range(4)]
            _check(lib.pt_vehicle_forces_array(*out, self._h, _arr(speed, n), _arr(accel, n), _arr(grade, n), n))
            vals = [to_result(o) for o in out]
        return dict(zip(("roll", "aero", "grade", "inertia"), vals))

    def tractive_force(self, speed, accel=0.0, grade=None):
        """(force, power): the tractive force demand at the wheels and F * v."""
        n = _length(speed, accel, grade)
        if n is None:
            f, p = ctypes.c_double(), ctypes.c_double()
            g = self.param("grade") if grade is None else float(grade)
            _check(lib.pt_vehicle_tractive_force(ctypes.byref(f), ctypes.byref(p), self._h, float(speed),
                                                 float(accel), g))
            return f.value, p.value
        f, p = (ctypes.c_double * n)(), (ctypes.c_double * n)()
        _check(lib.pt_vehicle_tractive_force_array(f, p, self._h, _arr(speed, n), _arr(accel, n),
                                                   _arr(grade, n), n))
        return to_result(f), to_result(p)

    def max_tractive_force(self, speed, grade=None):
        """The adhesion-limited tractive force."""
        n = _length(speed, grade)
        if n is None:
            f = ctypes.c_double()
            g = self.param("grade") if grade is None else float(grade)
            _check(lib.pt_vehicle_max_tractive_force(ctypes.byref(f), self._h, float(speed), g))
            return f.value
        f = (ctypes.c_double * n)()
        _check(lib.pt_vehicle_max_tractive_force_array(f, self._h, _arr(speed, n), _arr(grade, n), n))
        return to_result(f)

    def dynamic_factor(self, speed, tractive_force):
        """D = (F_t - F_aero) / (m g) (paper 000)."""
        n = _length(speed, tractive_force)
        if n is None:
            d = ctypes.c_double()
            _check(lib.pt_vehicle_dynamic_factor(ctypes.byref(d), self._h, float(speed), float(tractive_force)))
            return d.value
        d = (ctypes.c_double * n)()
        _check(lib.pt_vehicle_dynamic_factor_array(d, self._h, _arr(speed, n), _arr(tractive_force, n), n))
        return to_result(d)

    def terrain_id(self, name):
        """The id of a tracked vehicle's terrain."""
        t = ctypes.c_int32()
        _check(lib.pt_vehicle_terrain_id(ctypes.byref(t), self._h, name.encode()))
        return t.value

    def track_forces(self, speed, accel=0.0, grade=None, radius=math.inf, terrain=0):
        """(outer, inner, sum, power) of a tracked vehicle; radius 0 or inf is
        straight running; terrain is an id or a name (or a sequence of them)."""
        if isinstance(terrain, str):
            terrain = self.terrain_id(terrain)
        elif not isinstance(terrain, int):
            terrain = [self.terrain_id(t) if isinstance(t, str) else int(t) for t in terrain]
        n = _length(speed, accel, grade, radius, None if isinstance(terrain, int) else terrain)
        if n is None:
            out = [ctypes.c_double() for _ in range(4)]
            g = self.param("grade") if grade is None else float(grade)
            _check(lib.pt_vehicle_track_forces(*[ctypes.byref(o) for o in out], self._h, float(speed),
                                               float(accel), g, float(radius), terrain))
            return tuple(o.value for o in out)
        out = [(ctypes.c_double * n)() for _ in range(4)]
        ter = [terrain] * n if isinstance(terrain, int) else terrain
        _check(lib.pt_vehicle_track_forces_array(*out, self._h, _arr(speed, n), _arr(accel, n), _arr(grade, n),
                                                 _arr(radius, n), (ctypes.c_int32 * n)(*ter), n))
        return tuple(to_result(o) for o in out)
