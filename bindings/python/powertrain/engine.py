"""Engine models: a measured map (paper 001) or a Willans engine (paper 002).

    import powertrain
    with powertrain.Engine.builtin("engine_si41_geo_1l") as e:
        print(e.rated_power())                  # (W, rad/s)
        print(e.fuel_rate(300.0, 50.0))         # g/s at one point
        print(e.fuel_rate([200, 300], [40, 50]))  # arrays (numpy if available)
        speed, torque, fuel = e.optimal_point(20e3)

Units: rad/s, N*m, W, g/s, g/kWh. Points outside the operating envelope raise
RangeError (speed) or InfeasibleError (torque), as the C library documents.
"""
import ctypes

from ._arrays import to_result
from ._native import call_text, check as _check, doubles, lib, EngineHandle
from .core import Component
from .results import OptimalPoint, RatedPower, WillansFit

_MODELS = {0: "map", 1: "willans"}


def _is_number(x):
    return isinstance(x, (int, float))


class Engine(Component):
    """An engine handle (pt_engine). Build with from_json, from_file or builtin."""

    _prefix = "pt_engine"
    _free = staticmethod(lib.pt_engine_free)

    # ---- properties -------------------------------------------------------

    @property
    def model(self):
        """"map" or "willans"."""
        m = ctypes.c_int32()
        _check(lib.pt_engine_get_model(ctypes.byref(m), self._h))
        return _MODELS[m.value]

    def rated_power(self):
        """RatedPower(power_w, speed_rad_s)."""
        p, w = ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_engine_rated_power(ctypes.byref(p), ctypes.byref(w), self._h))
        return RatedPower(p.value, w.value)

    def speed_limits(self):
        """dict of stall, min_running, idle and max speed, rad/s."""
        v = [ctypes.c_double() for _ in range(4)]
        _check(lib.pt_engine_speed_limits(*[ctypes.byref(x) for x in v], self._h))
        return dict(zip(("stall", "min_running", "idle", "max"), (x.value for x in v)))

    def properties(self):
        """dict of inertia_kg_m2, torque_time_constant_s, fuel_lhv_j_g,
        fuel_density_g_l, displacement_m3 (0 if not given)."""
        v = [ctypes.c_double() for _ in range(5)]
        _check(lib.pt_engine_properties(*[ctypes.byref(x) for x in v], self._h))
        keys = ("inertia_kg_m2", "torque_time_constant_s", "fuel_lhv_j_g", "fuel_density_g_l", "displacement_m3")
        return dict(zip(keys, (x.value for x in v)))

    def willans_parameters(self):
        """dict of the Willans parameters (SI units) and geometry; Willans engines only."""
        p = (ctypes.c_double * 7)()
        s, r, z = ctypes.c_double(), ctypes.c_double(), ctypes.c_int32()
        _check(lib.pt_engine_willans_parameters(p, ctypes.byref(s), ctypes.byref(r), ctypes.byref(z), self._h))
        keys = ("e00", "e01_s_per_m", "e02_s2_per_m2", "e10_per_pa", "e11_s_per_m_pa", "p_mloss0_pa",
                "p_mloss2_pa_s2_per_m2")
        out = dict(zip(keys, list(p)))
        out.update(stroke_m=s.value, bore_to_stroke=r.value, cylinders=z.value)
        return out

    # ---- queries ----------------------------------------------------------

    def _speed_query(self, one, many, speed):
        if _is_number(speed):
            y = ctypes.c_double()
            _check(one(ctypes.byref(y), self._h, float(speed)))
            return y.value
        ws = doubles(speed)
        out = (ctypes.c_double * len(ws))()
        _check(many(out, self._h, ws, len(ws)))
        return to_result(out)

    def _point_query(self, one, many, speed, torque):
        if _is_number(speed) and _is_number(torque):
            y = ctypes.c_double()
            _check(one(ctypes.byref(y), self._h, float(speed), float(torque)))
            return y.value
        ws, ts = doubles(speed), doubles(torque)
        if len(ws) != len(ts):
            raise ValueError("speed and torque differ in length")
        out = (ctypes.c_double * len(ws))()
        _check(many(out, self._h, ws, ts, len(ws)))
        return to_result(out)

    def max_torque(self, speed):
        """Full-load torque, N*m, at a speed or a sequence of speeds."""
        return self._speed_query(lib.pt_engine_max_torque, lib.pt_engine_max_torque_array, speed)

    def drag_torque(self, speed):
        """Closed-throttle (motoring) torque, N*m, <= 0."""
        return self._speed_query(lib.pt_engine_drag_torque, lib.pt_engine_drag_torque_array, speed)

    def fuel_rate(self, speed, torque):
        """Fuel rate, g/s."""
        return self._point_query(lib.pt_engine_fuel_rate, lib.pt_engine_fuel_rate_array, speed, torque)

    def bsfc(self, speed, torque):
        """Brake specific fuel consumption, g/kWh (torque > 0)."""
        return self._point_query(lib.pt_engine_bsfc, lib.pt_engine_bsfc_array, speed, torque)

    def efficiency(self, speed, torque):
        """Brake efficiency T*w / (fuel rate * LHV); 0 without brake power."""
        return self._point_query(lib.pt_engine_efficiency, lib.pt_engine_efficiency_array, speed, torque)

    def optimal_point(self, power):
        """OptimalPoint(speed_rad_s, torque_nm, fuel_rate_g_s) of the best-efficiency point at a power, W."""
        w, t, f = ctypes.c_double(), ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_engine_optimal_point(ctypes.byref(w), ctypes.byref(t), ctypes.byref(f), self._h,
                                           float(power)))
        return OptimalPoint(w.value, t.value, f.value)

    def optimal_line(self):
        """The precomputed optimal operating line: dict of power_w, speed_rad_s,
        torque_nm and fuel_g_s arrays."""
        needed = ctypes.c_size_t()
        code = lib.pt_engine_optimal_line(None, None, None, None, 0, ctypes.byref(needed), self._h)
        if code not in (0, -7):
            _check(code)
        n = needed.value
        arrays = [(ctypes.c_double * n)() for _ in range(4)]
        _check(lib.pt_engine_optimal_line(*arrays, n, ctypes.byref(needed), self._h))
        keys = ("power_w", "speed_rad_s", "torque_nm", "fuel_g_s")
        return {k: to_result(a) for k, a in zip(keys, arrays)}

    def torque_response(self, torque, command, dt):
        """Torque after dt seconds of the first-order lag towards command."""
        y = ctypes.c_double()
        _check(lib.pt_engine_torque_response(ctypes.byref(y), self._h, float(torque), float(command), float(dt)))
        return y.value

    # ---- new engines ------------------------------------------------------

    def _new(self, fn, *args):
        out = EngineHandle()
        _check(fn(ctypes.byref(out), self._h, *args))
        return Engine._wrap(out)

    def scale_power(self, power_w):
        """A new engine with this rated power (see pt_engine_scale_power)."""
        return self._new(lib.pt_engine_scale_power, float(power_w))

    @classmethod
    def generic(cls, technology, rated_power_w, displacement_l, **keys):
        """A generic engine ("model": "generic"): technology "na_si", "turbo_si",
        "atkinson_si" or "diesel", from its rated power and displacement; other
        keys of docs/json.md (cylinders=4, bore_to_stroke=0.9, ...) as keywords."""
        doc = {"type": "engine", "model": "generic", "technology": technology,
               "rated_power_w": float(rated_power_w), "displacement_l": float(displacement_l)}
        doc.update(keys)
        return cls.from_json(doc)

    def scale_displacement(self, displacement_m3):
        """A new engine of this displacement at constant bore-to-stroke ratio (BMEP and BSFC
        kept at the same mean piston speed; a map needs its displacement_l)."""
        return self._new(lib.pt_engine_scale_displacement, float(displacement_m3))

    def scale_bore_to_stroke(self, ratio):
        """A new Willans engine with this bore-to-stroke ratio at the same displacement."""
        return self._new(lib.pt_engine_scale_bore_to_stroke, float(ratio))

    def fit_willans(self, stroke_m, cylinders, displacement_m3=0.0):
        """Least-squares Willans fit of this map engine: WillansFit(engine, rms_error_g_s, relative_rms_error).
        displacement_m3 <= 0 uses the map's."""
        out = EngineHandle()
        rms, rel = ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_engine_fit_willans(ctypes.byref(out), ctypes.byref(rms), ctypes.byref(rel), self._h,
                                         float(displacement_m3), float(stroke_m), int(cylinders)))
        return WillansFit(Engine._wrap(out), rms.value, rel.value)
