"""Electric machine (powertrain.Motor) over pt_motor_* (include/powertrain/motor.h)."""
import ctypes

from ._arrays import to_result
from ._native import call_text, check as _check, doubles, lib, MotorHandle
from ._params import family
from .core import Component
from .results import Flagged

_ENVELOPES = {"peak": 0, "continuous": 1}
_PARAMS = family("motor_param").ids  # name -> pt_motor_param_id, from the library's table
FLAG_TORQUE, FLAG_SPEED, FLAG_INPUT = 1, 2, 4


def _env(envelope):
    try:
        return _ENVELOPES[envelope]
    except KeyError:
        raise ValueError("envelope must be 'peak' or 'continuous', got %r" % (envelope,)) from None


def _scalar(x):
    return isinstance(x, (int, float))


class Motor(Component):
    """A motor/generator: torque envelope, losses, electrical power.

    Speeds in rad/s, torques in N·m, powers in W (positive drawn from the
    bus). Queries take a number or a sequence (list or numpy array); the
    sequence forms use the C array functions. `envelope` is "peak" or
    "continuous"."""

    _prefix = "pt_motor"
    _free = staticmethod(lib.pt_motor_free)

    def scaled(self, torque_factor=1.0, speed_factor=1.0):
        """A new Motor: torques × torque_factor, speeds × speed_factor (paper 002)."""
        out = MotorHandle()
        _check(lib.pt_motor_scale(ctypes.byref(out), self._h, float(torque_factor), float(speed_factor)))
        return Motor._wrap(out)

    def param(self, name):
        """A scalar property: a key of _PARAMS (max_speed_rad_s, peak_power_w, ...)."""
        v = ctypes.c_double()
        _check(lib.pt_motor_param(ctypes.byref(v), self._h, _PARAMS[name]))
        return v.value

    def max_torque(self, speed, envelope="peak"):
        """Largest motoring torque (>= 0) at a speed or speeds."""
        return self._limits(speed, envelope)[0]

    def min_torque(self, speed, envelope="peak"):
        """Largest generating torque, as a number <= 0."""
        return self._limits(speed, envelope)[1]

    def _limits(self, speed, envelope):
        e = _env(envelope)
        if _scalar(speed):
            hi, lo = ctypes.c_double(), ctypes.c_double()
            _check(lib.pt_motor_max_torque(ctypes.byref(hi), self._h, float(speed), e))
            _check(lib.pt_motor_min_torque(ctypes.byref(lo), self._h, float(speed), e))
            return hi.value, lo.value
        ws = doubles(speed)
        hi, lo = (ctypes.c_double * len(ws))(), (ctypes.c_double * len(ws))()
        _check(lib.pt_motor_torque_limits_array(hi, lo, self._h, ws, len(ws), e))
        return to_result(hi), to_result(lo)

    def efficiency(self, speed, torque):
        if _scalar(speed) and _scalar(torque):
            v = ctypes.c_double()
            _check(lib.pt_motor_efficiency(ctypes.byref(v), self._h, float(speed), float(torque)))
            return v.value
        ws, ts = self._pair(speed, torque)
        out = (ctypes.c_double * len(ws))()
        _check(lib.pt_motor_efficiency_array(out, self._h, ws, ts, len(ws)))
        return to_result(out)

    def electric_power(self, speed, torque, envelope="peak", strict=True):
        """P_el at (speed, torque). With strict=False the sequence form returns
        Flagged(values, flags) instead of raising for points outside the envelope."""
        e = _env(envelope)
        if _scalar(speed) and _scalar(torque):
            v = ctypes.c_double()
            _check(lib.pt_motor_electric_power(ctypes.byref(v), self._h, float(speed), float(torque), e))
            return v.value
        ws, ts = self._pair(speed, torque)
        out, flags = (ctypes.c_double * len(ws))(), (ctypes.c_int32 * len(ws))()
        code = lib.pt_motor_electric_power_array(out, flags, self._h, ws, ts, len(ws), e)
        if strict:
            _check(code)
            return to_result(out)
        if code not in (0, -5, -9):  # PT_E_RANGE / PT_E_INFEASIBLE are reported in flags
            _check(code)
        return Flagged(to_result(out), list(flags))

    def torque_from_power(self, speed, power, envelope="peak"):
        """The shaft torque that draws `power` W from the bus at `speed`."""
        e = _env(envelope)
        if _scalar(speed) and _scalar(power):
            v = ctypes.c_double()
            _check(lib.pt_motor_torque_from_power(ctypes.byref(v), self._h, float(speed), float(power), e))
            return v.value
        ws, ps = self._pair(speed, power)
        out = (ctypes.c_double * len(ws))()
        _check(lib.pt_motor_torque_from_power_array(out, None, self._h, ws, ps, len(ws), e))
        return to_result(out)

    def inertia_torque(self, accel_rad_s2):
        v = ctypes.c_double()
        _check(lib.pt_motor_inertia_torque(ctypes.byref(v), self._h, float(accel_rad_s2)))
        return v.value

    def torque_response(self, torque, command, dt):
        v = ctypes.c_double()
        _check(lib.pt_motor_torque_response(ctypes.byref(v), self._h, float(torque), float(command), float(dt)))
        return v.value

    @staticmethod
    def _pair(a, b):
        xs, ys = doubles(a), doubles(b)
        if len(xs) != len(ys):
            raise ValueError("the two sequences differ in length")
        return xs, ys
