"""Backward (quasi-static) drive-cycle simulation (include/powertrain/backward.h).

    sim = powertrain.BackwardSimulation.from_file("examples/vehicles/paper001_tmed_phev.json")
    summary = sim.run(powertrain.Cycle.builtin("WLTC_3b"))        # a dict
    print(summary["fuel_l_per_100km"], summary["energy_audit"]["rel_error"])
    soc = sim.channel("soc")                                       # numpy array (or list)
    cs = sim.run("UDDS", charge_sustaining=True)                  # a built-in cycle by name
    cold = sim.run("UDDS", engine_temp_c=20.0)                     # a cold start: the engine warms up
    ftp = sim.ftp75()                                              # EPA's FTP-75: bags and composite, a dict

The simulator reads the powertrain's "control" object (docs/json.md). A
missed step (the powertrain cannot follow the trace) is a result:
summary["misses"].
"""
import ctypes
import os
import json

from ._arrays import to_result
from ._native import check as _check, lib, BackwardHandle
from ._params import family
from .core import _Handle
from .cycle import Cycle
from .powertrain_ import Powertrain
from .results import Range, Table

CHARGE_SUSTAINING = 1

CHANNELS = family("backward_channel").names  # by id, from the library's tables
FIGURES = family("backward_figure").names
PARAMS = family("backward_param").names
FTP_FIGURES = family("backward_ftp").names



def _text(fn, h):
    needed = ctypes.c_size_t(0)
    fn(None, 0, ctypes.byref(needed), h)
    buf = ctypes.create_string_buffer(needed.value or 1)
    _check(fn(buf, needed.value, ctypes.byref(needed), h))
    return buf.value.decode("utf-8")


class BackwardSimulation(_Handle):
    """A backward simulator for one powertrain; keeps the results of its last run."""

    _free = staticmethod(lib.pt_backward_free)

    def __init__(self, powertrain, _owned=False):
        """From a powertrain object with a C handle (`_h`), e.g. another binding's Powertrain
        (held, never closed by this object: see core._Handle)."""
        out = BackwardHandle()
        _check(lib.pt_backward_new(ctypes.byref(out), powertrain._h))
        _Handle.__init__(self, out)
        self._powertrain = self._hold(powertrain, _owned)  # the C simulator borrows it
        self._cycle = None

    @classmethod
    def from_json(cls, text):
        """From a powertrain JSON document (a vehicle file's text)."""
        return cls(Powertrain.from_json(text), _owned=True)

    @classmethod
    def from_file(cls, path):
        return cls(Powertrain.open(path), _owned=True)

    def _use_cycle(self, cycle):
        """Hold the cycle of a run (its results refer to its steps) until the next one."""
        if isinstance(cycle, (str, os.PathLike)):
            cycle = Cycle.open(cycle)
        h = cycle._h
        if self._cycle is not None:
            self._let_go(self._cycle)
        self._cycle = self._hold(cycle)
        return h

    def set_param(self, name, value):
        """A run parameter by name (PARAMS: "engine_thermal" 0 hot / 1 from the initial temperature,
        "engine_temp_initial_c", "ambient_c", "ftp_soak_s"); ValueError outside its range."""
        if name not in PARAMS:
            raise KeyError("unknown parameter %r (one of %s)" % (name, ", ".join(PARAMS)))
        _check(lib.pt_backward_set_param(self._h, PARAMS.index(name), float(value)))

    def get_param(self, name):
        if name not in PARAMS:
            raise KeyError("unknown parameter %r (one of %s)" % (name, ", ".join(PARAMS)))
        out = ctypes.c_double()
        _check(lib.pt_backward_get_param(ctypes.byref(out), self._h, PARAMS.index(name)))
        return out.value

    def _temperatures(self, engine_temp_c, ambient_c):
        if ambient_c is not None:
            self.set_param("ambient_c", ambient_c)
        if engine_temp_c is not None:
            self.set_param("engine_temp_initial_c", engine_temp_c)
            self.set_param("engine_thermal", 1)

    def run(self, cycle, soc0=None, charge_sustaining=False, engine_temp_c=None, ambient_c=None):
        """Simulate a Cycle (or a built-in cycle's name); returns summary(). engine_temp_c: a cold
        start from that temperature (sets the parameters "engine_temp_initial_c" and
        "engine_thermal" = 1, kept for later runs; set_param("engine_thermal", 0) for hot again)."""
        self._temperatures(engine_temp_c, ambient_c)
        h = self._use_cycle(cycle)
        flags = CHARGE_SUSTAINING if charge_sustaining else 0
        _check(lib.pt_backward_run(self._h, h, -1.0 if soc0 is None else float(soc0), flags))
        return self.summary()

    def ftp75(self, soc0=None, engine_temp_c=None, ambient_c=None, soak_s=None):
        """EPA's FTP-75 on the built-in UDDS: cold bag 1 from engine_temp_c (default the parameter,
        25 C), bag 2, the soak (soak_s, default 600 s), hot bag 3, EPA's 0.43/0.57 weighting.
        Returns the dict of FTP figures (FTP_FIGURES, and "soak_s"); the channels and summary()
        are then those of the cold bags 1 + 2."""
        if ambient_c is not None:
            self.set_param("ambient_c", ambient_c)
        if engine_temp_c is not None:
            self.set_param("engine_temp_initial_c", engine_temp_c)
        if soak_s is not None:
            self.set_param("ftp_soak_s", soak_s)
        _check(lib.pt_backward_ftp75(self._h, -1.0 if soc0 is None else float(soc0)))
        return self.summary()["ftp75"]

    def range(self, cycle, soc0=None):
        """Range of a BEV on the cycle repeated until the battery cannot supply a
        step (EPA's multi-cycle range test): (range_m, repetitions). The results
        are then those of the last repetition."""
        h = self._use_cycle(cycle)
        out = ctypes.c_double()
        reps = ctypes.c_int32()
        _check(lib.pt_backward_range(ctypes.byref(out), ctypes.byref(reps), self._h, h,
                                     -1.0 if soc0 is None else float(soc0)))
        return Range(out.value, reps.value)

    def gear_strategy(self):
        """The gear choice that ran: "shift_map", "engine_speed_rule", ..., or "least_fuel" (an ideal bound)."""
        return lib.pt_backward_gear_strategy(self._h).decode()

    def summary(self):
        """Figures, mode shares, energy audit, misses and the strategy used, as a dict."""
        return json.loads(_text(lib.pt_backward_summary_json, self._h))

    def figure(self, name):
        out = ctypes.c_double()
        _check(lib.pt_backward_figure(ctypes.byref(out), self._h, FIGURES.index(name)))
        return out.value

    def channel(self, name):
        """One time series of the last run (one value per cycle step), SI units."""
        if name not in CHANNELS:
            raise KeyError("unknown channel %r (one of %s)" % (name, ", ".join(CHANNELS)))
        needed = ctypes.c_size_t(0)
        lib.pt_backward_channel(None, 0, ctypes.byref(needed), self._h, CHANNELS.index(name))
        buf = (ctypes.c_double * needed.value)()
        _check(lib.pt_backward_channel(buf, needed.value, ctypes.byref(needed), self._h, CHANNELS.index(name)))
        return to_result(buf)

    def channels(self):
        """Every channel: a Table (a dict name -> array, one value per step, with to_pandas())."""
        return Table({name: self.channel(name) for name in CHANNELS})

    def to_pandas(self):
        """The last run's channels as a pandas DataFrame (one row per step)."""
        return self.channels().to_pandas()

    def to_csv(self):
        return _text(lib.pt_backward_to_csv, self._h)
