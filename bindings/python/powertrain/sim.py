"""Forward (dynamic) simulation with an FMI-like state machine (include/powertrain/sim.h,
docs/testbench.md).

    sim = powertrain.Sim.from_file("vehicle.json")
    sim.setup(dt_s=0.01, initial_soc=0.5)
    sim.initialise()
    sim.set("accel_pedal", 0.4)
    sim.step()
    print(sim.get("speed_m_s"), sim.get("engine_on"))
    state = sim.snapshot()          # bytes
    sim.restore(state)

    result = powertrain.Sim.from_file("vehicle.json").run_cycle("WLTC_3b")
    print(result["fuel_kg"], result["speed_rms_error_kmh"])
"""
import ctypes
import os
import json as _json

from ._arrays import to_result
from ._native import check as _check, lib, SimHandle
from ._params import family
from .core import _Handle
from .cycle import Cycle
from .powertrain_ import Powertrain
from .results import Table

PHASES = ["created", "setup", "initialised", "stepping", "terminated"]
_SUMMARY = family("sim_summary").names

# names by id, from the library's tables (powertrain/param.h)
PARAMS = family("sim_param").names
INPUTS = family("sim_input").names
OUTPUTS = family("sim_output").names
_OUT_COUNT = len(OUTPUTS)


def _id(fn, name):
    if isinstance(name, int):
        return name
    out = ctypes.c_int32()
    _check(fn(ctypes.byref(out), name.encode()))
    return out.value



class Sim(_Handle):
    """A forward simulation of a powertrain. Build with from_file() or
    from_json() (the powertrain is owned by the Sim), or Sim(handle_owner)
    with any object whose ``_h`` is a pt_powertrain handle (held, never
    closed by the Sim: see core._Handle)."""

    _free = staticmethod(lib.pt_sim_free)

    def __init__(self, powertrain, _owned=False):
        out = SimHandle()
        _check(lib.pt_sim_new(ctypes.byref(out), powertrain._h))
        super().__init__(out)
        self._pt = self._hold(powertrain, _owned)  # the simulation borrows it

    @classmethod
    def from_file(cls, path):
        return cls(Powertrain.open(path), _owned=True)

    @classmethod
    def from_json(cls, text):
        if isinstance(text, dict):
            text = _json.dumps(text)
        return cls(Powertrain.from_json(text), _owned=True)

    # ---- state machine ----------------------------------------------------
    @property
    def phase(self):
        out = ctypes.c_int32()
        _check(lib.pt_sim_phase_of(ctypes.byref(out), self._h))
        return PHASES[out.value]

    def setup(self, **params):
        """CREATED -> SETUP, then set the parameters given by name."""
        _check(lib.pt_sim_setup(self._h))
        for k, v in params.items():
            self.set_param(k, v)
        return self

    def set_param(self, name, value):
        _check(lib.pt_sim_set_param(self._h, _id(lib.pt_sim_param_id, name), float(value)))

    def get_param(self, name):
        out = ctypes.c_double()
        _check(lib.pt_sim_get_param(ctypes.byref(out), self._h, _id(lib.pt_sim_param_id, name)))
        return out.value

    def initialise(self):
        _check(lib.pt_sim_initialise(self._h))
        return self

    def set(self, name, value):
        """Set an input by name or id."""
        _check(lib.pt_sim_set_input(self._h, _id(lib.pt_sim_input_id, name), float(value)))

    def get_input(self, name):
        out = ctypes.c_double()
        _check(lib.pt_sim_get_input(ctypes.byref(out), self._h, _id(lib.pt_sim_input_id, name)))
        return out.value

    def get(self, name=None):
        """An output by name or id; all outputs as a dict without a name."""
        if name is None:
            buf = (ctypes.c_double * _OUT_COUNT)()
            _check(lib.pt_sim_get_outputs(buf, _OUT_COUNT, self._h))
            return dict(zip(OUTPUTS, list(buf)))
        out = ctypes.c_double()
        _check(lib.pt_sim_get_output(ctypes.byref(out), self._h, _id(lib.pt_sim_output_id, name)))
        return out.value

    def step(self, n=1):
        for _ in range(int(n)):
            _check(lib.pt_sim_step(self._h))

    def snapshot(self):
        """The full state as bytes (versioned; for this powertrain and library)."""
        need = ctypes.c_size_t()
        lib.pt_sim_snapshot(None, 0, ctypes.byref(need), self._h)
        buf = ctypes.create_string_buffer(need.value)
        _check(lib.pt_sim_snapshot(buf, need.value, ctypes.byref(need), self._h))
        return buf.raw[:need.value]

    def restore(self, state):
        data = bytes(state)
        _check(lib.pt_sim_restore(self._h, data, len(data)))

    def terminate(self):
        _check(lib.pt_sim_terminate(self._h))

    def reset(self):
        _check(lib.pt_sim_reset(self._h))

    # ---- whole cycles --------------------------------------------------------
    def run_cycle(self, cycle, decimation=None, **params):
        """Drive a cycle (a Cycle or a built-in name) with the built-in driver.
        From CREATED the simulation is set up (with `params`) and initialised
        first. Returns a dict of the summary; with `decimation` also
        "series": a Table {output name: values every `decimation` steps} (to_pandas())."""
        if isinstance(cycle, (str, os.PathLike)):
            cycle = Cycle.open(cycle)
        if self.phase == "created":
            self.setup(**params)
        elif params:
            for k, v in params.items():
                self.set_param(k, v)
        if self.phase == "setup":
            self.initialise()
        summary = (ctypes.c_double * len(_SUMMARY))()
        rows = ctypes.c_size_t()
        series = None
        if decimation:
            probe = (ctypes.c_double * 1)()
            code = lib.pt_sim_run_cycle(None, 0, probe, 0, ctypes.byref(rows), self._h, cycle._h, int(decimation))
            if code != -7:  # PT_E_BUFFER_TOO_SMALL
                _check(code)
            series = (ctypes.c_double * (rows.value * _OUT_COUNT))()
            _check(lib.pt_sim_run_cycle(summary, len(_SUMMARY), series, len(series), ctypes.byref(rows), self._h,
                                        cycle._h, int(decimation)))
        else:
            _check(lib.pt_sim_run_cycle(summary, len(_SUMMARY), None, 0, None, self._h, cycle._h, 1))
        out = dict(zip(_SUMMARY, list(summary)))
        out["fuel_tank_empty"] = bool(out["fuel_tank_empty"])
        out["steps"] = int(out["steps"])
        if series is not None:
            n = rows.value
            flat = list(series)[:n * _OUT_COUNT]
            out["series"] = Table({name: to_result(flat[k::_OUT_COUNT]) for k, name in enumerate(OUTPUTS)})
        return out
