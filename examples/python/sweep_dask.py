#!/usr/bin/env python3
"""A study of many independent DP runs on a Dask cluster (or, without Dask,
on local processes): the optimal fuel of paper 001's plug-in hybrid on
every standard cycle, with DP and with ECMS, and the gap between them.

    PYTHONPATH=bindings/python python3 examples/python/sweep_dask.py [--scheduler ADDRESS]

With --scheduler it joins an existing Dask cluster (``dask-scheduler`` plus
``dask-worker`` processes on any machines that can import powertrain);
without it a LocalCluster of two workers is started. Every task runs in a
worker; the results come back in task order and are the same on any
executor (tests/python/test_sweep.py checks that on a LocalCluster).
"""
import argparse
import sys

import powertrain.sweep as sweep

CYCLES = ["UDDS", "HWFET", "US06", "NEDC", "WLTC_3b", "JC08", "CLTC_P", "FTP75"]


def optimal_fuel(task):
    """One task in a worker: DP or ECMS of the vehicle on the cycle."""
    import powertrain
    params = dict(soc_points=task["soc_points"], split_points=task["split_points"], soc_initial=0.5,
                  final_min=0.49, final_max=0.51)
    kp = 0.0
    if task["method"] == "dp":
        r = powertrain.optimal_dp(task["vehicle"], task["cycle"], **params)
    else:
        try:
            r = powertrain.ecms(task["vehicle"], task["cycle"], **params)
        except powertrain.InfeasibleError as e:
            if "jumps from" not in str(e):
                raise  # a step without a feasible control: no feedback helps
            kp = 10.0  # no constant s sustains the charge: SOC feedback (docs/models.md)
            r = powertrain.ecms(task["vehicle"], task["cycle"], ecms_feedback=kp, **params)
    return {"cycle": task["cycle"], "method": task["method"], "fuel_g": r["fuel_g"], "soc_final": r["soc_final"],
            "engine_starts": r["engine_starts"], "ecms_feedback": kp}


def tasks(vehicle):
    return [{"vehicle": vehicle, "cycle": c, "method": m, "soc_points": 61, "split_points": 21}
            for c in CYCLES for m in ("dp", "ecms")]


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scheduler", help="address of a running Dask scheduler")
    ap.add_argument("--vehicle", default="examples/vehicles/paper001_tmed_phev.json")
    a = ap.parse_args(argv)
    try:
        from dask.distributed import Client, LocalCluster
    except ImportError:
        print("Dask not installed (Debian: python3-distributed): using local processes")
        results = sweep.run(tasks(a.vehicle), function=optimal_fuel)
    else:
        if a.scheduler:
            with Client(a.scheduler) as client:
                results = sweep.run(tasks(a.vehicle), function=optimal_fuel, executor=client)
        else:
            with LocalCluster(n_workers=2, threads_per_worker=1, dashboard_address=None) as cluster, \
                    Client(cluster) as client:
                results = sweep.run(tasks(a.vehicle), function=optimal_fuel, executor=client)
    by = {(r["cycle"], r["method"]): r for r in results}
    # fuel with the engine starts (the vehicle's start fuel); DP prices them, ECMS does not
    print("%-8s %12s %7s %12s %7s %8s  %s" % ("cycle", "DP fuel g", "starts", "ECMS fuel g", "starts", "gap",
                                             "ECMS feedback kp"))
    for c in CYCLES:
        dp, ec = by[(c, "dp")], by[(c, "ecms")]
        print("%-8s %12.1f %7d %12.1f %7d %7.2f %%  %g" % (c, dp["fuel_g"], dp["engine_starts"], ec["fuel_g"],
                                                          ec["engine_starts"],
                                                          100 * (ec["fuel_g"] - dp["fuel_g"]) / dp["fuel_g"],
                                                          ec["ecms_feedback"]))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
