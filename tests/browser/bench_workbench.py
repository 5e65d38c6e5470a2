"""How long the workbench's server takes to answer an edit (meson benchmark
`workbench_server`): POST /api/analyse over HTTP on 127.0.0.1, each request
an edit of the 2nd gear ratio of paper 000's hybrid (a full rebuild: the
powertrain, every mode's report, the five curves per gear, the fields).
Prints the median, 90th percentile and maximum of the round trip and of
the server's own time, then the drive-cycle and DP endpoints.

    python3 tests/browser/bench_workbench.py [N]         # N edits (default 100)
    python3 tests/browser/bench_workbench.py --calls N   # api.analyse N times, no HTTP:
        valgrind --tool=callgrind python3 ... --calls 11 minus --calls 1, over 10,
        is the instruction count of one edit (noise-free)
"""
import http.client
import json
import os
import statistics
import sys
import threading
import time

from powertrain import web
from powertrain.web import api

HERE = os.path.dirname(os.path.abspath(__file__))
HEV = os.path.join(HERE, "..", "..", "examples", "vehicles", "paper000_hev.json")


def pct(xs, p):
    xs = sorted(xs)
    return xs[min(len(xs) - 1, int(round(p / 100 * (len(xs) - 1))))]


def main(argv):
    with open(HEV, encoding="utf-8") as f:
        doc = json.load(f)
    if argv[:1] == ["--calls"]:
        for i in range(int(argv[1])):
            api.analyse({"document": doc, "mode": "hybrid", "edit": {"field": "ratios", "value": "3.5, %g" % (1.6 + 0.01 * (i % 20))}})
        return 0
    n = int(argv[0]) if argv else 100
    srv = web.make_server("127.0.0.1", 0)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    conn = http.client.HTTPConnection("127.0.0.1", srv.server_address[1], timeout=60)

    def post(path, body):
        data = json.dumps(body).encode()
        t0 = time.perf_counter()
        conn.request("POST", path, data, {"Content-Type": "application/json"})
        r = conn.getresponse()
        out = json.loads(r.read())
        return (time.perf_counter() - t0) * 1e3, r.status, out

    rt, own, size = [], [], 0
    post("/api/analyse", {"document": doc, "mode": "hybrid"})  # warm up
    for i in range(n):
        ms, status, out = post("/api/analyse", {"document": doc, "mode": "hybrid",
                                                "edit": {"field": "ratios", "value": "3.5, %g" % (1.6 + 0.01 * (i % 20))}})
        assert status == 200, out
        rt.append(ms)
        own.append(out["server_ms"])
    size = len(json.dumps(out))
    cpu = []  # the same edits in-process: this thread's CPU time, which other processes' load barely moves
    for i in range(n):
        c0 = time.thread_time()
        api.analyse({"document": doc, "mode": "hybrid", "edit": {"field": "ratios", "value": "3.5, %g" % (1.6 + 0.01 * (i % 20))}})
        json.dumps(out)
        cpu.append((time.thread_time() - c0) * 1e3)
    print("analyse (edit a gear ratio), %d requests, response %d bytes:" % (n, size))
    print("  round trip  median %.1f ms, p90 %.1f ms, max %.1f ms" % (statistics.median(rt), pct(rt, 90), max(rt)))
    print("  server      median %.1f ms, p90 %.1f ms, max %.1f ms" % (statistics.median(own), pct(own, 90), max(own)))
    print("  CPU time    median %.1f ms, p90 %.1f ms (api.analyse and the JSON encoding, in-process)"
          % (statistics.median(cpu), pct(cpu, 90)))
    print("  load average while measuring: %.1f (%d cores)" % (os.getloadavg()[0], os.cpu_count()))
    for path, body in (("/api/cycle", {"document": doc, "cycle": "WLTC_3b", "method": "backward"}),
                       ("/api/cycle", {"document": doc, "cycle": "WLTC_3b", "method": "forward"}),
                       ("/api/dp", {"document": json.loads(api.builtin_text("paper001_tmed_phev", "powertrain")),
                                    "cycle": "WLTC_3b"})):
        times = []
        for _ in range(3):
            ms, status, out = post(path, body)
            assert status == 200, out
            times.append(ms)
        print("%s %s: median of 3 %.0f ms" % (path, body.get("method", ""), statistics.median(times)))
    conn.close()
    srv.shutdown()
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
