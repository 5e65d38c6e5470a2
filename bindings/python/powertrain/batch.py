"""Batch runs (include/powertrain/batch.h): many powertrains x cycles by the
backward simulation on all cores, one row per run.

    import powertrain.batch as batch
    rows = batch.run(["examples/vehicles/paper000_ice.json", "paper000_ev"], ["UDDS", "HWFET"])
    rows[0]["fuel_g"], rows[0]["status"]                 # a list of dicts
    frame = batch.to_frame(rows)                         # a pandas DataFrame when pandas is present

A run that fails (a powertrain the backward model does not support) is a
row with its "status" and "message"; its figures are None. Vehicles are
Powertrain objects, JSON text or dicts, file paths or built-in names;
cycles are Cycle objects, file paths or built-in names.

On a cluster, the same runs through the sizing sweeps' executor route
(powertrain.sweep.run: a Dask client, or any concurrent.futures executor),
each task a block of vehicles run by the C batch in its worker:

    rows = batch.run_distributed(vehicle_texts, ["UDDS"], executor=client, block=100)
"""
import ctypes
import json
import os

from ._native import PROGRESS_FN, BatchHandle, CallbackGuard, call_text, check as _check, lib
from ._params import family
from .core import _Handle
from .cycle import Cycle
from .powertrain_ import Powertrain

COLUMNS = family("batch_column").names  # by id, from the library's table


def _powertrain(v):
    """(Powertrain, owned) from an object, JSON text or dict, a path or a built-in name."""
    if isinstance(v, Powertrain):
        return v, False
    if isinstance(v, dict) or (isinstance(v, str) and v.lstrip().startswith("{")):
        return Powertrain.from_json(v), True
    if isinstance(v, (str, os.PathLike)) and os.path.exists(v):
        return Powertrain.from_file(v), True
    if isinstance(v, str):
        return Powertrain.builtin(v), True
    raise TypeError("a vehicle is a Powertrain, JSON text or dict, a file path or a built-in name, got %r" % (v,))


def _cycle(c):
    if isinstance(c, Cycle):
        return c, False
    if isinstance(c, (str, os.PathLike)) and os.path.exists(c):
        return Cycle.from_file(c), True
    if isinstance(c, str):
        return Cycle.builtin(c), True
    raise TypeError("a cycle is a Cycle, a file path or a built-in name, got %r" % (c,))


def _name(x, i, kind):
    if isinstance(x, (str, os.PathLike)) and not str(x).lstrip().startswith("{"):
        return str(x)
    return "%s %d" % (kind, i)


class Batch(_Handle):
    """Powertrains and cycles (held while the batch lives) and the table of their last run."""

    _free = staticmethod(lib.pt_batch_free)

    def __init__(self, vehicles=(), cycles=()):
        out = BatchHandle()
        _check(lib.pt_batch_new(ctypes.byref(out)))
        _Handle.__init__(self, out)
        self.vehicle_names, self.cycle_names = [], []
        for v in vehicles:
            self.add_powertrain(v)
        for c in cycles:
            self.add_cycle(c)

    def add_powertrain(self, vehicle, name=None):
        """Add a vehicle (see the module docstring); returns its index."""
        p, owned = _powertrain(vehicle)
        name = name or _name(vehicle, len(self.vehicle_names), "vehicle")
        k = ctypes.c_size_t()
        _check(lib.pt_batch_add_powertrain(ctypes.byref(k), self._h, p._h, name.encode()))
        self._hold(p, owned)  # the C batch borrows it
        self.vehicle_names.append(name)
        return k.value

    def add_cycle(self, cycle, name=None):
        c, owned = _cycle(cycle)
        name = name or _name(cycle, len(self.cycle_names), "cycle")
        k = ctypes.c_size_t()
        _check(lib.pt_batch_add_cycle(ctypes.byref(k), self._h, c._h, name.encode()))
        self._hold(c, owned)
        self.cycle_names.append(name)
        return k.value

    def run(self, threads=0, progress=None):
        """Run every vehicle on every cycle on `threads` worker threads (0: every
        core); `progress(done, total)` is called on this thread, a true return
        cancels (CancelledError). Returns rows()."""
        guard = CallbackGuard()
        pcb = (PROGRESS_FN(guard.wrap(lambda done, total, _ud: int(bool(progress(done, total)))))
               if progress else PROGRESS_FN())
        with self._calling_back() as h:
            guard.check(lib.pt_batch_run(h, int(threads), pcb, None))
        return self.rows()

    def rows(self):
        """The table: one dict per run (vehicle, cycle, vehicle_index, cycle_index,
        the COLUMNS, status, message); a failed run's COLUMNS are None."""
        n = ctypes.c_size_t()
        _check(lib.pt_batch_run_count(ctypes.byref(n), self._h))
        vals = (ctypes.c_double * len(COLUMNS))()
        vi, ci, st = ctypes.c_size_t(), ctypes.c_size_t(), ctypes.c_int32()
        out = []
        for r in range(n.value):
            _check(lib.pt_batch_result(vals, len(COLUMNS), ctypes.byref(vi), ctypes.byref(ci), ctypes.byref(st),
                                       self._h, r))
            ok = st.value == 0
            row = {"vehicle": self.vehicle_names[vi.value], "cycle": self.cycle_names[ci.value],
                   "vehicle_index": vi.value, "cycle_index": ci.value}
            for k, name in enumerate(COLUMNS):
                row[name] = vals[k] if ok else None
            row["misses"] = int(row["misses"]) if ok else None
            row["status"] = lib.pt_status_name(st.value).decode()
            row["message"] = call_text(lib.pt_batch_message, self._h, r)
            out.append(row)
        return out

    def to_csv(self):
        return call_text(lib.pt_batch_to_csv, self._h)

    def to_json(self):
        return json.loads(call_text(lib.pt_batch_to_json, self._h))


def run(vehicles, cycles, threads=0, progress=None):
    """Every vehicle on every cycle (see the module docstring); a list of dicts."""
    with Batch(vehicles, cycles) as b:
        return b.run(threads, progress)


def to_frame(rows):
    """The rows as a pandas DataFrame when pandas is importable, else the rows."""
    try:
        import pandas
    except ImportError:
        return rows
    return pandas.DataFrame(rows)


def run_task(task):
    """One block of a distributed batch, run in a worker: ``{"vehicles": [...],
    "cycles": [...], "threads": 1, "first": index of its first vehicle}``
    (vehicles as JSON text, paths or built-in names); its rows, with the
    vehicle indices of the whole batch."""
    rows = run(task["vehicles"], task["cycles"], task.get("threads", 1))
    for r in rows:
        r["vehicle_index"] += task.get("first", 0)
    return rows


def run_distributed(vehicles, cycles, executor=None, block=100, threads=1):
    """The batch in blocks of `block` vehicles on `executor` (a Dask client, any
    concurrent.futures executor; default: processes on every core), through
    powertrain.sweep.run; each block runs in its worker on `threads` threads.
    Rows in the order of run(); vehicles must be JSON text, paths or names (they
    travel to the workers)."""
    from . import sweep
    vehicles, cycles = list(vehicles), list(cycles)
    tasks = [{"vehicles": vehicles[i:i + block], "cycles": cycles, "threads": threads, "first": i}
             for i in range(0, len(vehicles), block)]
    rows = []
    for part in sweep.run(tasks, function=run_task, executor=executor):
        rows.extend(part)
    return rows
