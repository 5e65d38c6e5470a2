"""Battery pack (powertrain.Battery) over pt_battery_* (include/powertrain/battery.h)."""
import ctypes

from ._arrays import to_result
from ._native import call_text, check as _check, doubles, lib, BatteryHandle
from ._params import family
from .core import Component
from .results import Flagged, OpenCircuit, PowerLimits

_PARAMS = family("battery_param").ids  # name -> pt_battery_param_id, from the library's table
FLAG_POWER, FLAG_LIMIT, FLAG_SOC, FLAG_INPUT = 1, 2, 4, 8


def _scalar(x):
    return isinstance(x, (int, float))


class Battery(Component):
    """An Rint battery pack (paper 002 eq. 11-13). SOC is a fraction; current
    and power are positive when discharging."""

    _prefix = "pt_battery"
    _free = staticmethod(lib.pt_battery_free)

    def scaled_capacity(self, factor):
        """A new Battery: capacity × factor, Voc kept, resistance ÷ factor (paper 002)."""
        out = BatteryHandle()
        _check(lib.pt_battery_scale_capacity(ctypes.byref(out), self._h, float(factor)))
        return Battery._wrap(out)

    def with_series(self, modules_in_series):
        """A new Battery with another number of modules in series."""
        out = BatteryHandle()
        _check(lib.pt_battery_scale_series(ctypes.byref(out), self._h, int(modules_in_series)))
        return Battery._wrap(out)

    def param(self, name):
        v = ctypes.c_double()
        _check(lib.pt_battery_param(ctypes.byref(v), self._h, _PARAMS[name]))
        return v.value

    def open_circuit(self, soc):
        """OpenCircuit(voltage_v, resistance_discharge_ohm, resistance_charge_ohm) of the pack at an SOC."""
        v, rd, rc = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_battery_open_circuit(ctypes.byref(v), ctypes.byref(rd), ctypes.byref(rc), self._h, float(soc)))
        return OpenCircuit(v.value, rd.value, rc.value)

    def current(self, soc, power, strict=True):
        """Current (A) for a terminal power (W) at an SOC (eq. 11). With
        strict=False the sequence form returns Flagged(values, flags)."""
        if _scalar(soc) and _scalar(power):
            v = ctypes.c_double()
            _check(lib.pt_battery_current(ctypes.byref(v), self._h, float(soc), float(power)))
            return v.value
        ss, ps = doubles(soc), doubles(power)
        if len(ss) != len(ps):
            raise ValueError("soc and power differ in length")
        out, flags = (ctypes.c_double * len(ss))(), (ctypes.c_int32 * len(ss))()
        code = lib.pt_battery_current_array(out, flags, self._h, ss, ps, len(ss))
        if strict:
            _check(code)
            return to_result(out)
        if code not in (0, -5, -9):
            _check(code)
        return Flagged(to_result(out), list(flags))

    def terminal_voltage(self, soc, current):
        """V = Voc - R I at an SOC (or SOCs) and current(s)."""
        if _scalar(soc) and _scalar(current):
            v = ctypes.c_double()
            _check(lib.pt_battery_terminal_voltage(ctypes.byref(v), self._h, float(soc), float(current)))
            return v.value
        ss, cs = doubles(soc), doubles(current)
        if len(ss) != len(cs):
            raise ValueError("soc and current differ in length")
        out = (ctypes.c_double * len(ss))()
        _check(lib.pt_battery_terminal_voltage_array(out, self._h, ss, cs, len(ss)))
        return to_result(out)

    def soc_step(self, current, dt):
        """SOC change for a current over dt seconds (eq. 12-13)."""
        if _scalar(current):
            v = ctypes.c_double()
            _check(lib.pt_battery_soc_step(ctypes.byref(v), self._h, float(current), float(dt)))
            return v.value
        cs = doubles(current)
        out = (ctypes.c_double * len(cs))()
        _check(lib.pt_battery_soc_step_array(out, self._h, cs, len(cs), float(dt)))
        return to_result(out)

    def power_limits(self, soc):
        """PowerLimits(discharge_w >= 0, charge_w <= 0): the largest powers at an SOC or SOCs."""
        if _scalar(soc):
            hi, lo = ctypes.c_double(), ctypes.c_double()
            _check(lib.pt_battery_power_limits(ctypes.byref(hi), ctypes.byref(lo), self._h, float(soc)))
            return PowerLimits(hi.value, lo.value)
        ss = doubles(soc)
        hi, lo = (ctypes.c_double * len(ss))(), (ctypes.c_double * len(ss))()
        _check(lib.pt_battery_power_limits_array(hi, lo, self._h, ss, len(ss)))
        return PowerLimits(to_result(hi), to_result(lo))

    def energy(self, soc_from, soc_to):
        """Open-circuit energy (J) between two SOCs."""
        v = ctypes.c_double()
        _check(lib.pt_battery_energy(ctypes.byref(v), self._h, float(soc_from), float(soc_to)))
        return v.value
