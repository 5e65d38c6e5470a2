"""Per-run cost of the batch routes on 1,000 backward UDDS runs (100 varied
vehicles, as bench_batch.c: five architectures of tests/data/powertrains at
20 masses each, x 10 cycles): batch.run (the C batch in this process, the
vehicles built in the call), batch.run_distributed on a process pool and on
a local Dask cluster (2 workers; its first run only, as Dask keeps the
results of identical tasks; the cluster's start is not counted). Wall time.
Run: meson test -C build --benchmark batch_routes --verbose"""
import os
import re
import sys
import time

import powertrain.batch as batch


def main():
    DATA = sys.argv[1]
    files = ["p2_simple.json", "conventional_simple.json", "bev_simple.json", "series_simple.json", "coupled_simple.json"]
    texts = []
    for i in range(100):
        with open(os.path.join(DATA, files[i % 5])) as f:
            t = f.read()
        m = re.search(r'"mass_kg":\s*([0-9.]+)', t)
        mass = float(m.group(1)) * (0.8 + 0.4 * (i // 5) / 19.0)
        texts.append(t[:m.start()] + '"mass_kg": %.6g' % mass + t[m.end():])
    cycles = ["UDDS"] * 10
    n = len(texts) * len(cycles)
    def timeit(label, fn, repeats=3):
        best = 1e30
        for _ in range(repeats):
            t0 = time.perf_counter()
            rows = fn()
            dt = time.perf_counter() - t0
            best = min(best, dt)
        assert len(rows) == n and all(r["status"] == "PT_OK" for r in rows)
        print("%-58s %4d runs %7.3f s  %7.1f us per run (wall, best of %d)" % (label, n, best, best * 1e6 / n, repeats))
        return rows
    ref = timeit("batch.run, 2 threads (vehicles built in the call)", lambda: batch.run(texts, cycles, threads=2))
    p = timeit("run_distributed, 2 processes, blocks of 25 vehicles", lambda: batch.run_distributed(texts, cycles, block=25))
    assert [r["fuel_g"] for r in p] == [r["fuel_g"] for r in ref]
    try:
        import dask.distributed
    except ImportError:
        print("dask not installed")
        return
    with dask.distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True) as cl, dask.distributed.Client(cl) as client:
        d = timeit("run_distributed, Dask LocalCluster (2 workers), blocks of 25", lambda: batch.run_distributed(texts, cycles, executor=client, block=25), repeats=1)
        assert [r["fuel_g"] for r in d] == [r["fuel_g"] for r in ref]


if __name__ == "__main__":
    main()
