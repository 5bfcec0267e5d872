"""The control protocol over TCP: several clients, one game each, one shared model.

Stage: a ``Controller`` -> a threaded TCP server (standard library ``socketserver``). Each client
connection is one ``Play``; every client's requests go to the same controller, one request at a
time (a lock), so what one client's environment does updates the hypothesis every client plays
on. A client over ``max_clients`` gets one error line and is closed; a client that disconnects,
mid-game or not, frees its slot. With a token, a client that does not say ``hello`` with it in
its first line within ``HELLO_SECONDS`` gets one error line, is logged and closed, and nothing it
sent is read further. Each client's requests are paced to ``max_rate`` a second (a faster one
waits: its socket fills, nobody else's does). SIGINT and SIGTERM stop the server: it closes every
connection and returns.
"""

from __future__ import annotations

import signal
import socket
import socketserver
import threading
import time
from collections.abc import Callable, Iterator

from gisynth.control.auth import greet
from gisynth.control.controller import Controller, Play
from gisynth.control.lines import bounded_lines
from gisynth.control.protocol import error_reply, reply_line, respond
from gisynth.limits import DEFAULT_MAX_RATE

HELLO_SECONDS = 5.0
_END = b"\x00end"  # next()'s default: not a line bounded_lines can give


class Pace:
    """A token bucket: ``wait()`` returns at once while a client keeps to ``rate`` a second on
    average (bursts of up to one second's worth), and sleeps its thread otherwise."""

    def __init__(self, rate: int, clock: Callable[[], float] = time.monotonic,
                 sleep: Callable[[float], None] = time.sleep):
        self._rate, self._clock, self._sleep = rate, clock, sleep
        self._allowance = float(rate)
        self._last = clock()

    def wait(self) -> None:
        now = self._clock()
        self._allowance = min(self._rate, self._allowance + (now - self._last) * self._rate)
        self._last = now
        if self._allowance < 1:
            self._sleep((1 - self._allowance) / self._rate)
            self._allowance, self._last = 1.0, self._clock()
        self._allowance -= 1


class _Client(socketserver.StreamRequestHandler):
    server: ControlServer

    def handle(self) -> None:
        server = self.server
        if not server.admit(self.connection):
            message = f"the controller serves {server.max_clients} clients at a time (--max-clients): try later"
            self._send(reply_line(error_reply(message)))
            return
        try:
            play, pace = Play(), Pace(server.max_rate)
            lines = bounded_lines(self.rfile, server.max_line_bytes)
            if not self._greeted(lines, play, pace):
                return
            for line in lines:
                if not self._answer(line, play, pace):
                    return
        except OSError:  # the client went away mid-line
            return
        finally:
            server.release(self.connection)

    def _greeted(self, lines: Iterator[bytes | None], play: Play, pace: Pace) -> bool:
        """Read and answer the first line (in ``HELLO_SECONDS`` when a token is due); False: the
        client is refused, or gone."""
        server = self.server
        timed_out = threading.Event()

        def cut() -> None:  # a client that says nothing, or dribbles a line, must not hold its slot
            timed_out.set()
            try:
                self.connection.shutdown(socket.SHUT_RD)
            except OSError:  # already gone
                pass

        watchdog = threading.Timer(HELLO_SECONDS, cut) if server.token is not None else None
        if watchdog is not None:
            watchdog.start()
        try:
            line = next(lines, _END)
        finally:
            if watchdog is not None:
                watchdog.cancel()
        peer = ":".join(str(part) for part in self.client_address[:2])
        if line is _END or timed_out.is_set():
            if timed_out.is_set():
                server.log(f"refused {peer}: no hello within {HELLO_SECONDS:g} s")
                self._send(reply_line(error_reply(f"no hello within {HELLO_SECONDS:g} s: the connection is closed")))
            return False
        reply, refusal = greet(line, server.token)
        if refusal is not None:
            server.log(f"refused {peer}: {refusal}")
        if reply is None:
            return self._answer(line, play, pace)
        return self._send(reply) and refusal is None

    def _answer(self, line: bytes | None, play: Play, pace: Pace) -> bool:
        pace.wait()
        with self.server.lock:
            reply = respond(self.server.controller, play, line, self.server.max_line_bytes)
        return self._send(reply)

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

    def __init__(self, address: tuple[str, int], controller: Controller, max_clients: int, max_line_bytes: int,
                 token: bytes | None = None, max_rate: int = DEFAULT_MAX_RATE,
                 log: Callable[[str], None] = lambda message: None):
        super().__init__(address, _Client)
        self.controller = controller
        self.max_clients = max_clients
        self.max_line_bytes = max_line_bytes
        self.token = token
        self.max_rate = max_rate
        self.log = log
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
