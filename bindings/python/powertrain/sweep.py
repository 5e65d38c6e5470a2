"""Sweeps: many independent runs (sizing studies are thousands of DP runs)
on any ``concurrent.futures``-style executor.

    import powertrain.sweep as sweep
    results = sweep.run(tasks)                          # processes, all cores
    results = sweep.run(tasks, executor=my_executor)    # any executor
    with dask.distributed.Client(cluster) as client:    # a Dask cluster
        results = sweep.run(tasks, executor=client)

A task is a dict; ``function(task)`` computes its result in the worker (it
must be importable by the workers, i.e. a module-level function). The
default function, :func:`evaluate`, knows the task kinds listed in its
docstring. Results come back in task order; a task that raises re-raises
in the caller with the task's index in the message.
"""
import concurrent.futures
import os


def evaluate(task):
    """Run one task in this process. Kinds:

    - ``{"kind": "operating_points", "powertrain": JSON_TEXT, "points": [[v, a, grade, gear, u], ...]}``:
      the fuel rate and battery power of each operating point;
    - ``{"kind": "check", "document": JSON_TEXT}``: the document's description;
    - ``{"kind": "dp", "vehicle": JSON_TEXT or PATH, "cycle": NAME or PATH, "displacement_factor": d,
      "terrain": -1, "params": {...}}``: one sizing configuration's DP (the point dict of
      :mod:`powertrain.sizing`; make them with ``powertrain.sizing.dp_task``).
    """
    import powertrain
    kind = task.get("kind")
    if kind == "operating_points":
        with powertrain.Powertrain.from_json(task["powertrain"]) as p:
            out = []
            for v, a, grade, gear, u in task["points"]:
                op = p.operating_point(v, a, grade, int(gear), u)
                out.append((op["fuel_rate"], op["battery_power"], op["infeasible"]))
            return out
    if kind == "check":
        return powertrain.check(task["document"])
    if kind == "dp":
        from . import sizing
        return sizing.run_task(task)
    raise ValueError("unknown task kind %r" % (kind,))


class _Sequential:
    """An executor that runs each task at once in the caller (for debugging)."""

    def submit(self, fn, *args):
        f = concurrent.futures.Future()
        try:
            f.set_result(fn(*args))
        except BaseException as e:  # the caller re-raises
            f.set_exception(e)
        return f


def sequential():
    return _Sequential()


def run(tasks, function=evaluate, executor=None, max_workers=None):
    """Run ``function(task)`` for each task on ``executor`` (default: a
    ProcessPoolExecutor of ``max_workers`` or all cores) and return the
    results in task order."""
    tasks = list(tasks)
    own = executor is None
    if own:
        executor = concurrent.futures.ProcessPoolExecutor(max_workers=max_workers or os.cpu_count() or 1)
    try:
        futures = [executor.submit(function, t) for t in tasks]
        results = []
        for i, f in enumerate(futures):
            try:
                results.append(f.result())
            except Exception as e:
                raise type(e)("task %d: %s" % (i, e)) from e
        return results
    finally:
        if own:
            executor.shutdown()
