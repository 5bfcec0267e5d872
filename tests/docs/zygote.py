"""A pre-imported ``gisynth`` for the docs blocks: each command forks it instead of starting Python.

A docs page runs about 75 ``gisynth`` commands, and each start of Python with gisynth's imports
costs up to a second of CPU (issue 26: the docs blocks were a third of the default suite). ``serve`` imports
the CLI once, then forks a child per command; the checkout's ``.venv/bin/gisynth`` is ``SHIM``, a
bare interpreter that hands the server its argv, cwd, environment and its stdin, stdout and stderr
(as file descriptors), and exits with the child's code. The child runs what the console script runs
(``gisynth.cli.main``), so a block sees the same output, files and exit code; that the console
script itself starts is checked where a process boundary is the point (tests/control, tests/fuzz).

Run as ``python zygote.py SOCKET``: the server of one test module, ended by its fixture.
"""

from __future__ import annotations

import atexit
import json
import os
import signal
import socket
import sys
import threading
import traceback
from collections.abc import Callable

# The client: `python -I -S` (no site, no environment) starts in 20 ms; it only needs the socket.
SHIM = """\
import json, os, socket, sys
client = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
client.connect({socket!r})
request = json.dumps({{"argv": sys.argv, "cwd": os.getcwd(), "env": dict(os.environ)}}).encode()
socket.send_fds(client, [request], [0, 1, 2])
client.shutdown(socket.SHUT_WR)
reply = b"".join(iter(lambda: client.recv(64), b""))
sys.exit(int(reply) if reply else 1)  # no reply: the child died of a signal
"""


def _exit_code(error: SystemExit) -> int:
    """What the interpreter exits with for ``sys.exit(code)``: a message is printed and means 1."""
    if error.code is None or isinstance(error.code, int):
        return error.code or 0
    print(error.code, file=sys.stderr)
    return 1


def _run(connection: socket.socket, main: Callable[[], object]) -> None:
    """In the forked child: become the client's process, run the command, report its exit code."""
    message, fds, _, _ = socket.recv_fds(connection, 1 << 16, 3)
    message += b"".join(iter(lambda: connection.recv(1 << 16), b""))  # the client's SHUT_WR ends it
    request = json.loads(message)
    for fd, target in zip(fds, (0, 1, 2), strict=True):
        os.dup2(fd, target)
        os.close(fd)
    os.chdir(request["cwd"])
    os.environ.clear()
    os.environ.update(request["env"])
    sys.argv = request["argv"]
    signal.signal(signal.SIGCHLD, signal.SIG_DFL)
    try:
        main()
        code = 0
    except SystemExit as error:
        code = _exit_code(error)
    except BaseException:  # what the interpreter does with an uncaught exception
        traceback.print_exc()
        code = 1
    for thread in threading.enumerate():  # the interpreter waits for non-daemon threads
        if thread is not threading.main_thread() and not thread.daemon:
            thread.join()
    atexit._run_exitfuncs()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except OSError:
            pass
    connection.sendall(str(code).encode())


def _reap(signum: int, frame: object) -> None:
    """Wait for the finished children (so that their CPU time counts as this server's children's)."""
    try:
        while os.waitpid(-1, os.WNOHANG)[0]:
            pass
    except ChildProcessError:
        pass


def _preload() -> None:
    """Import every gisynth module once, here: a command imports what it needs when it runs (so a
    process pays only for its own command), which in a forked child would be afresh each time."""
    import importlib
    import pkgutil

    import gisynth

    for module in pkgutil.walk_packages(gisynth.__path__, "gisynth."):
        if module.name != "gisynth.__main__":  # which would run the CLI
            importlib.import_module(module.name)


def serve(path: str) -> None:
    from gisynth.cli import main

    _preload()
    sys.stdout.flush()
    signal.signal(signal.SIGCHLD, _reap)
    listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    listener.bind(path + ".part")
    listener.listen(64)
    os.rename(path + ".part", path)  # the socket appears once it accepts
    while True:
        connection, _ = listener.accept()
        if os.fork() == 0:  # the child never returns to this loop, whatever happens in it
            try:
                listener.close()
                _run(connection, main)
            except BaseException:
                traceback.print_exc()
            finally:
                os._exit(0)  # after _run's report; with none, the client exits 1
        connection.close()


if __name__ == "__main__":
    serve(sys.argv[1])
