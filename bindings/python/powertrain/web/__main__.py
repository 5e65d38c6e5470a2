"""python3 -m powertrain.web [VEHICLE] [--port N] [--host H] [--node-modules DIR]"""
import argparse
import json
import os
import sys

from .. import builtins
from .server import default_node_modules, make_server


def _initial(vehicle):
    """{"name", "document"} of a vehicle file or a built-in vehicle's name."""
    names = {b["name"] for b in builtins() if b["kind"] == "powertrain"}
    if vehicle in names:
        from .api import open_builtin
        return open_builtin({"name": vehicle})
    try:
        with open(vehicle, encoding="utf-8") as f:
            doc = json.load(f)
    except OSError as e:
        raise SystemExit("powertrain.web: %s: %s (and no built-in vehicle has that name: %s)"
                         % (vehicle, e.strerror, ", ".join(sorted(names))))
    except ValueError as e:
        raise SystemExit("powertrain.web: %s: not JSON: %s" % (vehicle, e))
    if not isinstance(doc, dict):
        raise SystemExit("powertrain.web: %s: expected a JSON object (a powertrain document)" % vehicle)
    return {"name": os.path.basename(vehicle), "document": doc}


def main(argv=None):
    ap = argparse.ArgumentParser(prog="python3 -m powertrain.web",
                                 description="Serve the libpowertrain workbench (docs/workbench.md).")
    ap.add_argument("vehicle", nargs="?", default="paper000_hev",
                    help="a powertrain JSON file or a built-in vehicle's name (default paper000_hev)")
    ap.add_argument("--port", type=int, default=8080, help="TCP port (0: any free port; default 8080)")
    ap.add_argument("--host", default="127.0.0.1",
                    help="address to bind (default 127.0.0.1: this machine only)")
    ap.add_argument("--node-modules", default=None,
                    help="the node_modules folder holding uplot (default: $PT_WEB_NODE_MODULES, else the one "
                         "next to this package's package.json)")
    ap.add_argument("--verbose", action="store_true", help="log every request to stderr")
    args = ap.parse_args(argv)
    if not 0 <= args.port <= 65535:
        ap.error("--port: expected 0 to 65535, got %d" % args.port)
    initial = _initial(args.vehicle)
    nm = args.node_modules or default_node_modules()
    try:
        srv = make_server(args.host, args.port, nm, initial, args.verbose)
    except OSError as e:
        raise SystemExit("powertrain.web: cannot listen on %s:%d: %s" % (args.host, args.port, e.strerror))
    host, port = srv.server_address[:2]
    if not os.path.isfile(os.path.join(nm, "uplot", "dist", "uPlot.iife.min.js")):
        print("powertrain.web: no chart library in %s (run `npm ci` in %s, or give --node-modules); "
              "the page will say so and show the figures without charts" % (nm, os.path.dirname(__file__)),
              file=sys.stderr)
    print("workbench: http://%s:%d/  (%s; Ctrl-C stops)" % (host if ":" not in host else "[%s]" % host, port,
                                                           initial["name"]), flush=True)
    try:
        srv.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        srv.server_close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
