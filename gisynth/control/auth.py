"""Who may talk to the controller: the shared secret of ``--token-file`` and a connection's first line.

Stage: a token file and a ``--listen`` host -> the token (or a refusal to serve) at start-up; a
connection's first line -> admitted or refused. Every client's observations update the one model
all clients plan on, so on TCP a client proves it holds the token in a ``hello`` before anything
else is read; without a token only loopback addresses are served. The comparison is in constant
time, on digests, so neither the token's bytes nor its length leak through timing.
"""

from __future__ import annotations

import hashlib
import hmac
import ipaddress
import socket
from pathlib import Path

from gisynth.control.protocol import MAX_TOKEN_CHARS, PROTOCOL_VERSION, Hello, error_reply, parse_request, reply_line
from gisynth.errors import GisynthError, Location
from gisynth.spec.input_files import read_input

HELLO = '{"type": "hello", "token": "..."}'


def read_token(path: Path) -> bytes:
    """The token in ``path`` (surrounding whitespace dropped), or the error that says why there is none."""
    token = read_input(path, "token file", GisynthError).strip()
    if not token:
        raise GisynthError("the token file is empty", Location(path))
    if len(token) > MAX_TOKEN_CHARS:
        raise GisynthError(f"the token is longer than {MAX_TOKEN_CHARS} characters", Location(path))
    return _digest(token)


def is_loopback(host: str) -> bool:
    """Whether every address ``host`` names is a loopback one (an unknown name is not: bind says why)."""
    try:
        return ipaddress.ip_address(host).is_loopback
    except ValueError:
        pass
    try:
        addresses = {str(info[4][0]) for info in socket.getaddrinfo(host, None)}
    except (OSError, UnicodeError):
        return False
    return bool(addresses) and all(ipaddress.ip_address(a.split("%")[0]).is_loopback for a in addresses)


def greet(line: bytes | None, token: bytes | None) -> tuple[bytes | None, str | None]:
    """What to do with a connection's first line: ``(reply, refusal)``.

    A hello gets a ``welcome`` (with ``token`` set, only if it carries the token); a refusal says
    why the client is closed, and ``reply`` is then its one error line. With no token, any other
    line is answered as a request (reply None).
    """
    request = parse_request(line) if line is not None else None
    if isinstance(request, Hello):
        if token is None or (request.token is not None and hmac.compare_digest(_digest(request.token), token)):
            return reply_line({"version": PROTOCOL_VERSION, "type": "welcome", "id": request.id}), None
        refusal = "no token" if request.token is None else "wrong token"
        return reply_line(error_reply(f"{refusal}: the connection is closed", request.id)), refusal
    if token is None:
        return None, None
    return reply_line(error_reply(f"authenticate first: the first line must be {HELLO}")), "no hello"


def _digest(token: str) -> bytes:
    return hashlib.sha256(token.encode("utf-8", "surrogatepass")).digest()
