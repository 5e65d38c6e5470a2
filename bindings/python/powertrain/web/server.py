"""The workbench's HTTP server (the standard library's http.server).

GET serves the page's files from static/ and the chart library from a
node_modules folder (nothing else: a path that leaves those folders, or any
other path, is 404); POST /api/<name> takes a JSON object (at most
MAX_BODY bytes) and answers JSON from api.py. Other methods get 405. Every
refusal is a 4xx with a JSON {"error": message}; an exception inside a
handler is a 500 with its message, and the server keeps serving.
"""
import http.server
import json
import mimetypes
import os
import socket
import socketserver
import sys
import time
import traceback
import urllib.parse

from . import api

MAX_BODY = 4 * 1024 * 1024   # a vehicle file with its maps is < 100 kB
STATIC = os.path.join(os.path.dirname(os.path.abspath(__file__)), "static")
# the chart library (npm: uplot), served under /vendor/uplot/
UPLOT_FILES = {"uPlot.iife.min.js": "dist/uPlot.iife.min.js", "uPlot.min.css": "dist/uPlot.min.css"}


def default_node_modules():
    """node_modules next to package.json (a source tree, after `npm ci` there),
    or the folder named by PT_WEB_NODE_MODULES (an installed package)."""
    env = os.environ.get("PT_WEB_NODE_MODULES")
    if env:
        return env
    return os.path.join(os.path.dirname(os.path.abspath(__file__)), "node_modules")


class Handler(http.server.BaseHTTPRequestHandler):
    server_version = "powertrain-workbench"
    protocol_version = "HTTP/1.1"
    timeout = 30  # seconds a connection may stay silent (a stalled client holds one thread, not the server)

    def setup(self):
        super().setup()
        # headers and body go out as two writes: without this, Nagle's algorithm holds the
        # body until the client's delayed ACK (40 ms on Linux), longer than the computation
        self.connection.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)

    # -- responses ---------------------------------------------------------
    def _send(self, code, body, ctype):
        self.send_response(code)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        self.send_header("X-Content-Type-Options", "nosniff")
        self.end_headers()
        if self.command != "HEAD":
            self.wfile.write(body)

    def _json(self, code, obj, document=None):
        try:
            body = json.dumps(obj, allow_nan=False).encode()
        except ValueError:  # a NaN or infinity from the library: 422 naming where, never invalid JSON
            code, body = 422, json.dumps(api.non_finite(obj, document).body()).encode()
        self._send(code, body, "application/json; charset=utf-8")

    def _error(self, code, message):
        self._json(code, {"error": message})

    def log_message(self, fmt, *args):
        if self.server.verbose:
            sys.stderr.write("%s - %s\n" % (self.address_string(), fmt % args))

    # -- GET: static files only --------------------------------------------
    def _file_for(self, path):
        """The file a GET path names, or None: only static/ and the chart
        library's files; a path that resolves outside them is refused."""
        if path in ("/", "/index.html"):
            return os.path.join(STATIC, "index.html")
        if path.startswith("/static/"):
            base = os.path.realpath(STATIC)
            full = os.path.realpath(os.path.join(base, path[len("/static/"):]))
            if full.startswith(base + os.sep) and os.path.isfile(full):
                return full
            return None
        if path.startswith("/vendor/uplot/"):
            rel = UPLOT_FILES.get(path[len("/vendor/uplot/"):])
            if rel:
                full = os.path.join(self.server.node_modules, "uplot", rel)
                if os.path.isfile(full):
                    return full
        return None

    def do_GET(self):
        path = urllib.parse.urlsplit(self.path).path
        try:
            path = urllib.parse.unquote(path, errors="strict")
        except UnicodeDecodeError:
            return self._error(400, "the path is not UTF-8")
        if "\0" in path:
            return self._error(400, "the path holds a NUL byte")
        if path.startswith("/api/"):
            return self._error(405, "%s takes POST" % path)
        f = self._file_for(path)
        if f is None:
            return self._error(404, "no such file: %s" % path)
        with open(f, "rb") as fh:
            data = fh.read()
        ctype = mimetypes.guess_type(f)[0] or "application/octet-stream"
        if ctype.startswith("text/") or ctype.endswith("javascript"):
            ctype += "; charset=utf-8"
        self._send(200, data, ctype)

    def do_HEAD(self):
        self.do_GET()

    # -- POST: the JSON API -------------------------------------------------
    def do_POST(self):
        path = urllib.parse.urlsplit(self.path).path
        route = api.ROUTES.get(path)
        if route is None:
            self.close_connection = True
            return self._error(404, "no API endpoint %s" % path)
        length = self.headers.get("Content-Length")
        if length is None:
            self.close_connection = True
            return self._error(411, "a POST needs a Content-Length")
        try:
            n = int(length)
            if n < 0:
                raise ValueError
        except ValueError:
            self.close_connection = True
            return self._error(400, "Content-Length: expected a non-negative integer, got %r" % length)
        if n > MAX_BODY:
            self.close_connection = True  # the body is not read
            return self._error(413, "the body is %d bytes; the limit is %d" % (n, MAX_BODY))
        try:
            raw = self.rfile.read(n)
        except TimeoutError:
            self.close_connection = True
            return self._error(408, "the body did not arrive within %d s" % self.timeout)
        if len(raw) < n:
            self.close_connection = True
            return self._error(400, "the body ended after %d of %d bytes" % (len(raw), n))
        try:
            body = json.loads(raw.decode("utf-8"), parse_constant=_no_constant)
        except (UnicodeDecodeError, ValueError) as e:
            return self._error(400, "the body is not JSON: %s" % e)
        except RecursionError:
            return self._error(400, "the body is not JSON this server reads: nested too deeply")
        if not isinstance(body, dict):
            return self._error(400, "the body must be a JSON object")
        t0 = time.perf_counter()
        try:
            out = route(body)
        except api.BadRequest as e:
            return self._error(400, str(e))
        except api.Refused as e:
            return self._json(422, e.body())
        except Exception as e:  # a bug: report it, keep serving
            traceback.print_exc()
            return self._error(500, "internal error: %s: %s" % (type(e).__name__, e))
        if route is api.catalogue:
            out["initial"] = self.server.initial
        out["server_ms"] = (time.perf_counter() - t0) * 1e3
        self._json(200, out, out.get("document"))

    def _refuse_method(self):
        self.close_connection = True
        self.send_response(405)
        body = json.dumps({"error": "method %s is not used (GET, HEAD, POST)" % self.command}).encode()
        self.send_header("Allow", "GET, HEAD, POST")
        self.send_header("Content-Type", "application/json; charset=utf-8")
        self.send_header("Content-Length", str(len(body)))
        self.end_headers()
        self.wfile.write(body)

    do_PUT = do_DELETE = do_PATCH = do_OPTIONS = do_TRACE = do_CONNECT = _refuse_method


def _no_constant(name):
    raise ValueError("%s is not JSON" % name)


class Server(socketserver.ThreadingMixIn, http.server.HTTPServer):
    """One thread per connection; each request builds its own library handles
    (a handle is used by one thread at a time, docs/design.md)."""
    daemon_threads = True
    allow_reuse_address = True

    def __init__(self, address, node_modules=None, initial=None, verbose=False):
        super().__init__(address, Handler)
        self.node_modules = node_modules or default_node_modules()
        self.initial = initial
        self.verbose = verbose


def make_server(host="127.0.0.1", port=8080, node_modules=None, initial=None, verbose=False):
    """A Server bound to host:port (port 0: any free port; see server_address)."""
    return Server((host, port), node_modules, initial, verbose)
