"""The control protocol over TCP: several clients, one game each, one shared model.

Stage: a ``Controller`` -> a threaded TCP server (standard library ``socketserver``). Each client
connection is one ``Play``; every client's requests go to the same controller, one request at a
time (a lock), so what one client's environment does updates the hypothesis every client plays
on. A client over ``max_clients`` gets one error line and is closed; a client that disconnects,
mid-game or not, frees its slot. SIGINT and SIGTERM stop the server: it closes every connection
and returns.
"""

from __future__ import annotations

import json
import signal
import socket
import socketserver
import threading
from collections.abc import Callable

from gisynth.control.controller import Controller, Play
from gisynth.control.lines import bounded_lines
from gisynth.control.protocol import error_reply, respond

DEFAULT_MAX_CLIENTS = 8


class _Client(socketserver.StreamRequestHandler):
    server: ControlServer

    def handle(self) -> None:
        server = self.server
        if not server.admit(self.connection):
            message = f"the controller serves {server.max_clients} clients at a time (--max-clients): try later"
            self._send((json.dumps(error_reply(message), ensure_ascii=False) + "\n").encode("utf-8"))
            return
        try:
            play = Play()
            for line in bounded_lines(self.rfile, server.max_line_bytes):
                with server.lock:
                    reply = respond(server.controller, play, line, server.max_line_bytes)
                if not self._send(reply):
                    return
        except OSError:  # the client went away mid-line
            return
        finally:
            server.release(self.connection)

    def _send(self, data: bytes) -> bool:
        try:
            self.wfile.write(data)
            return True
        except OSError:
            return False


class ControlServer(socketserver.ThreadingTCPServer):
    """A TCP server of the control protocol; ``serve`` runs it until a signal."""

    daemon_threads = True
    allow_reuse_address = True

    def __init__(self, address: tuple[str, int], controller: Controller, max_clients: int, max_line_bytes: int):
        super().__init__(address, _Client)
        self.controller = controller
        self.max_clients = max_clients
        self.max_line_bytes = max_line_bytes
        self.lock = threading.Lock()
        self._slots = threading.Lock()
        self._clients: set[socket.socket] = set()

    def admit(self, connection: socket.socket) -> bool:
        with self._slots:
            if len(self._clients) >= self.max_clients:
                return False
            self._clients.add(connection)
            return True

    def release(self, connection: socket.socket) -> None:
        with self._slots:
            self._clients.discard(connection)

    def close_clients(self) -> None:
        """Wake every client's thread blocked on a read: its connection ends."""
        with self._slots:
            for connection in self._clients:
                try:
                    connection.shutdown(socket.SHUT_RDWR)
                except OSError:
                    pass

    def serve(self, on_listening: Callable[[str, int], None]) -> None:
        """Serve until SIGINT or SIGTERM (call from the main thread: it installs the handlers)."""
        stop = threading.Event()
        previous = {sig: signal.signal(sig, lambda *_: stop.set()) for sig in (signal.SIGINT, signal.SIGTERM)}
        loop = threading.Thread(target=self.serve_forever, name="gisynth-control", daemon=True)
        loop.start()
        try:
            host, port = self.server_address[:2]
            on_listening(str(host), int(port))
            while not stop.wait(0.5):
                pass
        finally:
            self.shutdown()
            self.close_clients()
            self.server_close()
            for sig, handler in previous.items():
                signal.signal(sig, handler)
