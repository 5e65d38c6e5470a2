"""Driveline components: stepped gearbox, friction clutch, torque coupler
(paper 000) and planetary gear set (paper 002).

Speeds in rad/s, torques in N m, power in W. Gears are numbered from 1.
Array queries take sequences or numpy arrays (scalars broadcast) and return
numpy arrays when numpy is importable, lists otherwise.
"""
import ctypes
import json as _json
import math

from ._arrays import to_result
from ._native import call_text, check as _check, doubles, lib
from .core import Component
from .results import ClutchTorque, CouplerOutput, CouplerSpeeds, CouplerSplit, EnginePoint, EnginePoints, GearEfficiency, ShaftPoint

_CLUTCH_STATES = {"open": 0, "slipping": 1, "locked": 2}
_CLUTCH_NAMES = {v: k for k, v in _CLUTCH_STATES.items()}
_MEMBERS = {"sun": 0, "carrier": 1, "ring": 2}
_MEMBER_NAMES = {v: k for k, v in _MEMBERS.items()}


def _is_num(x):
    return isinstance(x, (int, float))


def _length(*values):
    n = None
    for v in values:
        if not _is_num(v):
            m = len(v)
            if n is not None and m != n:
                raise ValueError("array arguments differ in length (%d and %d)" % (n, m))
            n = m
    return n


def _darr(v, n):
    return (ctypes.c_double * n)(*([float(v)] * n)) if _is_num(v) else doubles(v)


def _iarr(v, n):
    vals = [int(v)] * n if isinstance(v, int) else [int(x) for x in (v.tolist() if hasattr(v, "tolist") else v)]
    return (ctypes.c_int32 * n)(*vals)


class Gearbox(Component):
    """Stepped gearbox with final drive ("type": "gearbox")."""

    _prefix = "pt_gearbox"
    _free = staticmethod(lib.pt_gearbox_free)

    @property
    def gear_count(self):
        return lib.pt_gearbox_gear_count(self._h)

    def ratio(self, gear):
        """Total ratio (gear ratio times final drive) of a gear."""
        r = ctypes.c_double()
        _check(lib.pt_gearbox_ratio(ctypes.byref(r), self._h, gear))
        return r.value

    def efficiency(self, gear):
        """GearEfficiency(forward, reverse): the total efficiency of a gear."""
        f, r = ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_gearbox_efficiency(ctypes.byref(f), ctypes.byref(r), self._h, gear))
        return GearEfficiency(f.value, r.value)

    def inertia(self, gear):
        """Inertia at the input shaft in a gear, kg m^2."""
        j = ctypes.c_double()
        _check(lib.pt_gearbox_inertia(ctypes.byref(j), self._h, gear))
        return j.value

    def _convert(self, scalar_fn, array_fn, gear, w, t):
        if isinstance(gear, int) and _is_num(w) and _is_num(t):
            a, b = ctypes.c_double(), ctypes.c_double()
            _check(scalar_fn(ctypes.byref(a), ctypes.byref(b), self._h, gear, float(w), float(t)))
            return ShaftPoint(a.value, b.value)
        n = _length(gear, w, t) if not isinstance(gear, int) else _length(w, t)
        oa, ob = (ctypes.c_double * n)(), (ctypes.c_double * n)()
        _check(array_fn(oa, ob, self._h, _iarr(gear, n), _darr(w, n), _darr(t, n), n))
        return ShaftPoint(to_result(oa), to_result(ob))

    def input(self, gear, w_out, t_out):
        """(w_in, t_in) for an output speed and torque (backward direction)."""
        return self._convert(lib.pt_gearbox_input, lib.pt_gearbox_input_array, gear, w_out, t_out)

    def output(self, gear, w_in, t_in):
        """(w_out, t_out) from the input speed and torque (forward direction)."""
        return self._convert(lib.pt_gearbox_output, lib.pt_gearbox_output_array, gear, w_in, t_in)

    def shift(self, current_gear, w_out, load):
        """The gear selected by the shift map (with hysteresis)."""
        g = ctypes.c_int32()
        _check(lib.pt_gearbox_shift(ctypes.byref(g), self._h, current_gear, float(w_out), float(load)))
        return g.value


class Clutch(Component):
    """Dry friction clutch, Coulomb model ("type": "clutch"). States are
    "open", "slipping" and "locked"."""

    _prefix = "pt_clutch"
    _free = staticmethod(lib.pt_clutch_free)

    @property
    def capacity(self):
        """Torque capacity when fully engaged, N m."""
        c = ctypes.c_double()
        _check(lib.pt_clutch_capacity(ctypes.byref(c), None, self._h))
        return c.value

    @property
    def inertia(self):
        c, j = ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_clutch_capacity(ctypes.byref(c), ctypes.byref(j), self._h))
        return j.value

    def torque(self, state, engagement, t_in, w_in, w_out):
        """ClutchTorque(friction_torque_nm, output_torque_nm, state): the new state for the state before the call."""
        if state not in _CLUTCH_STATES:
            raise ValueError("state must be one of %s" % ", ".join(_CLUTCH_STATES))
        t, to, st = ctypes.c_double(), ctypes.c_double(), ctypes.c_int32()
        _check(lib.pt_clutch_torque(ctypes.byref(t), ctypes.byref(to), ctypes.byref(st), self._h,
                                    _CLUTCH_STATES[state], float(engagement), float(t_in), float(w_in),
                                    float(w_out)))
        return ClutchTorque(t.value, to.value, _CLUTCH_NAMES[st.value])

    def slip_loss(self, t_friction, slip):
        """Friction power T * slip, W."""
        p = ctypes.c_double()
        _check(lib.pt_clutch_slip_loss(ctypes.byref(p), self._h, float(t_friction), float(slip)))
        return p.value


class Coupler(Component):
    """Torque coupler of paper 000 ("type": "torque_coupler"):
    T3 = S1 T1 + S2 T2, w3 = w1/S1 = w2/S2."""

    _prefix = "pt_coupler"
    _free = staticmethod(lib.pt_coupler_free)

    def output(self, t1, w1, t2, w2):
        """CouplerOutput(torque_nm, speed_rad_s) from the two inputs."""
        t3, w3 = ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_coupler_output(ctypes.byref(t3), ctypes.byref(w3), self._h, float(t1), float(w1),
                                     float(t2), float(w2)))
        return CouplerOutput(t3.value, w3.value)

    def input_speeds(self, w3):
        """CouplerSpeeds(input1_rad_s, input2_rad_s) for an output speed."""
        w1, w2 = ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_coupler_input_speeds(ctypes.byref(w1), ctypes.byref(w2), self._h, float(w3)))
        return CouplerSpeeds(w1.value, w2.value)

    def split(self, t3, w3, share2):
        """CouplerSplit(input1_torque_nm, input2_torque_nm) delivering t3 at w3 with the share share2 through input 2;
        share2 may be a sequence (returns arrays)."""
        if _is_num(share2):
            t1, t2 = ctypes.c_double(), ctypes.c_double()
            _check(lib.pt_coupler_split(ctypes.byref(t1), ctypes.byref(t2), self._h, float(t3), float(w3),
                                        float(share2)))
            return CouplerSplit(t1.value, t2.value)
        s = doubles(share2)
        n = len(s)
        o1, o2 = (ctypes.c_double * n)(), (ctypes.c_double * n)()
        _check(lib.pt_coupler_split_array(o1, o2, self._h, float(t3), float(w3), s, n))
        return CouplerSplit(to_result(o1), to_result(o2))

    def split_t2(self, t3, w3, t2):
        """t1 that, with input 2 giving t2, delivers t3 at w3."""
        t1 = ctypes.c_double()
        _check(lib.pt_coupler_split_t2(ctypes.byref(t1), self._h, float(t3), float(w3), float(t2)))
        return t1.value


class Planetary(Component):
    """Planetary gear set of paper 002 ("type": "planetary"). Members are
    "sun", "carrier", "ring"; torques are external (applied to the member)."""

    _prefix = "pt_planetary"
    _free = staticmethod(lib.pt_planetary_free)

    @property
    def roles(self):
        """{"engine": member, "motor": member, "output": member}."""
        e, m, o = ctypes.c_int32(), ctypes.c_int32(), ctypes.c_int32()
        _check(lib.pt_planetary_roles(ctypes.byref(e), ctypes.byref(m), ctypes.byref(o), self._h))
        return {"engine": _MEMBER_NAMES[e.value], "motor": _MEMBER_NAMES[m.value], "output": _MEMBER_NAMES[o.value]}

    def speed(self, unknown, sun=0.0, carrier=0.0, ring=0.0):
        """Speed of member `unknown` from the other two (Willis, eq. 18)."""
        w = ctypes.c_double()
        _check(lib.pt_planetary_speed(ctypes.byref(w), self._h, _MEMBERS[unknown], float(sun), float(carrier),
                                      float(ring)))
        return w.value

    def torques(self, member, torque):
        """{"sun": ..., "carrier": ..., "ring": ...} external torques from one (eq. 19)."""
        s, c, r = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_planetary_torques(ctypes.byref(s), ctypes.byref(c), ctypes.byref(r), self._h,
                                        _MEMBERS[member], float(torque)))
        return {"sun": s.value, "carrier": c.value, "ring": r.value}

    def check_speeds(self, sun, carrier, ring):
        """Raise RangeError if a member is over its speed limit."""
        _check(lib.pt_planetary_check_speeds(self._h, float(sun), float(carrier), float(ring)))

    def engine_point(self, w_out, t_out, w_motor):
        """EnginePoint(engine_speed_rad_s, engine_torque_nm, motor_torque_nm) for the
        output demand and a motor speed. A sequence of motor speeds returns
        EnginePoints (arrays plus `feasible` flags) and never raises for a speed limit."""
        if _is_num(w_motor):
            we, te, tm = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
            _check(lib.pt_planetary_engine_point(ctypes.byref(we), ctypes.byref(te), ctypes.byref(tm), self._h,
                                                 float(w_out), float(t_out), float(w_motor)))
            return EnginePoint(we.value, te.value, tm.value)
        wm = doubles(w_motor)
        n = len(wm)
        we, te, tm = (ctypes.c_double * n)(), (ctypes.c_double * n)(), (ctypes.c_double * n)()
        ok = (ctypes.c_int32 * n)()
        code = lib.pt_planetary_engine_points(we, te, tm, ok, self._h, float(w_out), float(t_out), wm, n)
        finite = math.isfinite(w_out) and math.isfinite(t_out) and all(math.isfinite(v) for v in wm)
        if code != 0 and not (code == -5 and finite):
            _check(code)  # raise for anything but a speed-limit report (PT_E_RANGE)
        return EnginePoints(to_result(we), to_result(te), to_result(tm), [bool(v) for v in ok])
