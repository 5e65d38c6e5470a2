"""Dynamic programming (pt_dp) with a model written in Python.

The model is called with arrays of (state, control) pairs, as in DPM (the
call layout of pt_dp_model_fn in include/powertrain/dp.h: per stage one call
over every grid node and control, control-major, then the boundary-line
search's calls of two states, and single states); it is slower than a C model
but gives the same optimum:

    def model(stage, x, u):          # n pairs
        x_next = ...; cost = ...; infeasible = ...   # n each; 0 = feasible
        return x_next, cost, infeasible

With numpy, x is a float64 array of the n states and u an (n, control_dims)
array, both views of the solver's own buffers (no copy; valid during the
call only; do not write to them): `u[:, 0]` is the first component of every
pair, and a vectorised model returns arrays. Without numpy, x is a
memoryview of the n states (format 'd') and u a ControlView: u[i] is pair
i's control vector (a tuple), u.column(c) a memoryview of component c.
Any sequence of n numbers is accepted back; another length or type raises
TypeError or ValueError naming the stage and the expected shape.

    dp = powertrain.DP(stages=100, controls=[[-1.0], [0.0], [1.0]])
    dp.set(state_points=61, state_min=0.4, state_max=0.8, state_initial=0.6,
           final_min=0.6, final_max=0.6)
    result = dp.solve(model)

A discrete state (engine off/on, a gear) rides along with set_modes(): each
control leads to a mode and a move between modes costs transition[d][e]:

    dp.set_modes([0, 1, 1], [[0.0, 0.4], [0.0, 0.0]])   # a start costs 0.4
    dp.set(mode_initial=0)
"""
import array
import ctypes

from ._arrays import _np, to_result
from ._native import DP_MODEL_FN, PROGRESS_FN, CallbackGuard, check as _check, lib, DpHandle
from ._params import family
from .core import _Handle

PARAMS = family("dp_param").ids  # name -> pt_dp_param, from the library's table
HANDLING = family("dp_handling").ids


class ControlView:
    """The controls of n pairs without numpy: u[i] is pair i's control
    vector, column(c) component c of every pair (zero-copy memoryviews of
    the solver's buffer, valid during the call)."""

    __slots__ = ("_cols", "_n")

    def __init__(self, cols, n):
        self._cols, self._n = cols, n

    def __len__(self):
        return self._n

    def __getitem__(self, i):
        if not -self._n <= i < self._n:
            raise IndexError("pair index out of range")
        return tuple(col[i] for col in self._cols)

    def __iter__(self):
        return zip(*self._cols)

    def column(self, c):
        return self._cols[c]


def _view(ptr, n, ctype, fmt):
    """A zero-copy view of n values at a ctypes pointer: a numpy array, or a
    memoryview of format fmt."""
    buf = (ctype * n).from_address(ctypes.addressof(ptr.contents)) if n else (ctype * 0)()
    if _np is not None:
        return _np.ctypeslib.as_array(buf)
    return memoryview(buf).cast("B").cast(fmt)


def _put(out, value, stage, name, n, code):
    """Copy the model's output `name` into the view `out` (n values)."""
    try:
        length = len(value)
    except TypeError:
        raise TypeError("DP model at stage %d: %s must be a sequence of %d numbers (one per (state, control) "
                        "pair), got %s" % (stage, name, n, type(value).__name__)) from None
    if length != n:
        raise ValueError("DP model at stage %d: %s has %d values, expected %d (one per (state, control) pair)"
                         % (stage, name, length, n))
    try:
        if _np is not None:
            v = _np.asarray(value, dtype=_np.int32 if code == "i" else _np.float64)
        else:
            v = array.array(code, [int(e) for e in value] if code == "i" else value)
    except (TypeError, ValueError, OverflowError) as e:
        raise TypeError("DP model at stage %d: %s must hold %d %s: %s"
                        % (stage, name, n, "integers" if code == "i" else "numbers", e)) from None
    if _np is not None and v.shape != (n,):
        raise ValueError("DP model at stage %d: %s has shape %s, expected (%d,)" % (stage, name, v.shape, n))
    out[:] = v


class DP(_Handle):
    """A DP solver over `stages` stages; `controls` is a list of control
    vectors (each a list of the same length)."""

    _free = staticmethod(lib.pt_dp_free)

    def __init__(self, stages, controls):
        controls = [list(map(float, c)) for c in controls]
        dims = len(controls[0]) if controls else 0
        if any(len(c) != dims for c in controls):
            raise ValueError("every control vector must have the same length")
        out = DpHandle()
        _check(lib.pt_dp_new(ctypes.byref(out), int(stages), len(controls), dims))
        super().__init__(out)
        self.stages, self.n_controls, self.dims = int(stages), len(controls), dims
        flat = [controls[j][c] for c in range(dims) for j in range(len(controls))]
        _check(lib.pt_dp_set_controls(self._h, (ctypes.c_double * len(flat))(*flat), len(flat)))
        self._keep = None

    def set(self, **params):
        """Set parameters by name: state_points, state_min, state_max,
        state_initial, final_min, final_max, final_tolerance,
        infeasible_handling ("boundary_line", "infinity", "penalty"),
        penalty_cost, threads, model_thread_safe, mode_initial (-1: free),
        memory_limit (bytes; 0 none)."""
        for name, value in params.items():
            if name == "infeasible_handling" and isinstance(value, str):
                value = HANDLING[value]
            _check(lib.pt_dp_set_param(self._h, PARAMS[name], float(value)))
        return self

    def set_modes(self, control_mode, transition):
        """The discrete state: control_mode is one mode per control (or a list
        per stage of such lists); transition[d][e] the cost of moving from
        mode d to mode e (finite, >= 0). set_modes(None, None) removes it."""
        if control_mode is None:
            _check(lib.pt_dp_set_modes(self._h, 1, None, 0, None, 0))
            self.modes = 1
            return self
        flat = [int(m) for row in control_mode for m in (row if isinstance(row, (list, tuple)) else [row])]
        modes = len(transition)
        if any(len(row) != modes for row in transition):
            raise ValueError("transition must be a square list of lists")
        t = [float(v) for row in transition for v in row]
        _check(lib.pt_dp_set_modes(self._h, modes, (ctypes.c_int32 * len(flat))(*flat), len(flat),
                                   (ctypes.c_double * len(t))(*t), len(t)))
        self.modes = modes
        return self

    def get(self, name):
        v = ctypes.c_double()
        _check(lib.pt_dp_get_param(ctypes.byref(v), self._h, PARAMS[name]))
        return v.value

    def solve(self, model, progress=None):
        """Solve with `model(stage, x, u) -> (x_next, cost, infeasible)`; an
        exception in the model cancels the solve and is re-raised."""
        dims = self.dims
        guard = CallbackGuard()

        # The solver calls the model on the same few buffers (one per stage
        # and worker, one for single states): their views are made once per
        # (addresses, n) and kept for this solve.
        views = {}

        def make_views(x_next, cost, infeasible, x, u, n):
            xs = _view(x, n, ctypes.c_double, "d")
            uv = _view(u, dims * n, ctypes.c_double, "d")
            if _np is not None:
                us = uv.reshape(dims, n).T
                xs.flags.writeable = us.flags.writeable = False
            else:
                us = ControlView([uv[c * n:(c + 1) * n] for c in range(dims)], n)
            return (xs, us, _view(x_next, n, ctypes.c_double, "d"), _view(cost, n, ctypes.c_double, "d"),
                    _view(infeasible, n, ctypes.c_int32, "i"))

        def c_model(x_next, cost, infeasible, stage, x, u, n, _ud):
            key = (ctypes.addressof(x_next.contents), ctypes.addressof(x.contents), n)
            v = views.get(key)
            if v is None:
                v = views[key] = make_views(x_next, cost, infeasible, x, u, n)
            out = model(stage, v[0], v[1])
            if not isinstance(out, (tuple, list)) or len(out) != 3:
                raise TypeError("DP model at stage %d: expected (x_next, cost, infeasible), each of %d values, got %s"
                                % (stage, n, type(out).__name__))
            _put(v[2], out[0], stage, "x_next", n, "d")
            _put(v[3], out[1], stage, "cost", n, "d")
            _put(v[4], out[2], stage, "infeasible", n, "i")
            return 0

        cb = DP_MODEL_FN(guard.wrap(c_model))
        pcb = (PROGRESS_FN(guard.wrap(lambda done, total, _ud: int(bool(progress(done, total)))))
               if progress else PROGRESS_FN())
        _check(lib.pt_dp_set_model(self._h, cb, None))
        _check(lib.pt_dp_set_progress(self._h, pcb, None))
        self._keep = (cb, pcb)  # only once set: a refused call leaves those of a running solve
        with self._calling_back() as h:
            guard.check(lib.pt_dp_solve(h))
        return self.result()

    def result(self):
        """dict: cost, backward_cost, state (stages+1), control (indices),
        stage_cost (with the mode moves), mode (stages+1), memory_bytes."""
        cost, back = ctypes.c_double(), ctypes.c_double()
        _check(lib.pt_dp_optimal_cost(ctypes.byref(cost), ctypes.byref(back), self._h))
        n = self.stages + 1
        xs, cs = (ctypes.c_double * n)(), (ctypes.c_double * n)()
        us = (ctypes.c_int32 * n)()
        needed = ctypes.c_size_t()
        _check(lib.pt_dp_trajectory(xs, us, cs, n, ctypes.byref(needed), self._h))
        ds = (ctypes.c_int32 * n)()
        _check(lib.pt_dp_mode_trajectory(ds, n, ctypes.byref(needed), self._h))
        mem = ctypes.c_size_t()
        _check(lib.pt_dp_memory_bytes(ctypes.byref(mem), self._h))
        return {"cost": cost.value, "backward_cost": back.value, "state": to_result(xs),
                "control": list(us)[:self.stages], "stage_cost": to_result(cs)[:self.stages],
                "mode": list(ds), "memory_bytes": mem.value}

    def cost_to_go(self, stage, x, mode=None):
        """Cost-to-go at a stage and state (of one mode, or the least over the modes)."""
        v = ctypes.c_double()
        if mode is None:
            _check(lib.pt_dp_cost_to_go(ctypes.byref(v), self._h, int(stage), float(x)))
        else:
            _check(lib.pt_dp_cost_to_go_mode(ctypes.byref(v), self._h, int(stage), int(mode), float(x)))
        return v.value

    def policy(self, stage, x, mode=0):
        """The optimal control at (stage, mode, x): (control index, next mode,
        value), by the forward pass's rule (calls the last solve's model)."""
        j, e, v = ctypes.c_int32(), ctypes.c_int32(), ctypes.c_double()
        _check(lib.pt_dp_policy(ctypes.byref(j), ctypes.byref(e), ctypes.byref(v), self._h, int(stage), int(mode),
                                float(x)))
        return j.value, e.value, v.value

    def forward_from(self, x0, mode=0):
        """The last solve's policy from another initial state: dict of cost,
        state, control, stage_cost, mode (calls the last solve's model)."""
        n = self.stages + 1
        xs, cs = (ctypes.c_double * n)(), (ctypes.c_double * n)()
        us, ds = (ctypes.c_int32 * n)(), (ctypes.c_int32 * n)()
        cost, needed = ctypes.c_double(), ctypes.c_size_t()
        _check(lib.pt_dp_forward_from(xs, us, cs, ds, n, ctypes.byref(needed), ctypes.byref(cost), self._h,
                                      float(x0), int(mode)))
        return {"cost": cost.value, "state": to_result(xs), "control": list(us)[:self.stages],
                "stage_cost": to_result(cs)[:self.stages], "mode": list(ds)}

    def boundary(self, mode=0):
        """The boundary lines and their costs-to-go: dict of low, high,
        low_cost, high_cost (stages+1 each)."""
        n = self.stages + 1
        lo, hi, clo, chi = [(ctypes.c_double * n)() for _ in range(4)]
        needed = ctypes.c_size_t()
        _check(lib.pt_dp_boundary(lo, hi, n, ctypes.byref(needed), self._h))
        _check(lib.pt_dp_boundary_cost(clo, chi, n, ctypes.byref(needed), self._h, int(mode)))
        return {"low": to_result(lo), "high": to_result(hi), "low_cost": to_result(clo), "high_cost": to_result(chi)}

    def workers_used(self):
        """Worker threads of the last solve."""
        w = ctypes.c_int32()
        _check(lib.pt_dp_workers_used(ctypes.byref(w), self._h))
        return w.value

    def infeasibility(self):
        """(stage, reason) of the last infeasible solve."""
        st, r = ctypes.c_int32(), ctypes.c_int32()
        _check(lib.pt_dp_infeasibility(ctypes.byref(st), ctypes.byref(r), self._h))
        return st.value, r.value
