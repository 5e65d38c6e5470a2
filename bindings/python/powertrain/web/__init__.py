"""The workbench: paper 000's performance window (and drive-cycle, DP and
compare tabs) as a page in the browser, served by the library's own
bindings. Start it with

    python3 -m powertrain.web [VEHICLE] [--port N] [--host H]

(docs/workbench.md). The server is server.py, what it computes api.py, the
page's inputs fields.py; the page is static/ (no physics in JavaScript).
"""
from .server import MAX_BODY, Server, make_server

__all__ = ["MAX_BODY", "Server", "make_server"]
