"""The campaign's limits and scheduler-address check, importable without the campaign's stack.

The command line checks ``--workers``, ``--scheduler`` and ``--max-failed-share`` with these before it
imports :mod:`hil.studies.campaign` (whose runners import the whole closed loop, several seconds on a
busy machine), so a refused option is refused at once. :mod:`hil.studies.campaign.execute` and
:mod:`hil.studies.campaign.executors` export the same names.
"""
from __future__ import annotations

import os
import socket

__all__ = ["CampaignError", "check_scheduler_address", "probe_dask_port", "max_workers", "MAX_WORKERS", "FAILED_SHARE_LIMIT",
           "SCHEMES"]

#: The command exits 1 when more than this share of the cases failed or timed out (and always when all did).
FAILED_SHARE_LIMIT = 0.5
#: Hard ceiling of worker processes of a LocalCluster (besides 4 per CPU).
MAX_WORKERS = 64
#: Address schemes of a Dask scheduler.
SCHEMES = ("tcp", "tls", "ws", "wss", "inproc", "ucx")


class CampaignError(ValueError):
    """A campaign that cannot start (bad output folder, unreachable scheduler, ...): exit status 2."""


def max_workers() -> int:
    """The most LocalCluster worker processes a campaign starts: 4 per CPU, at most :data:`MAX_WORKERS`."""
    return min(MAX_WORKERS, 4 * (os.cpu_count() or 1))


def check_scheduler_address(address) -> tuple:
    """``(scheme, host, port)`` of a scheduler address, or CampaignError naming what was expected."""
    expect = "expected tcp://HOST:PORT (or HOST:PORT), the address 'dask scheduler' prints"
    if not isinstance(address, str) or not address.strip():
        raise CampaignError(f"--scheduler {address!r}: empty; {expect}")
    scheme, sep, rest = address.strip().partition("://")
    if not sep:
        scheme, rest = "tcp", address.strip()
    if scheme not in SCHEMES:
        raise CampaignError(f"--scheduler {address!r}: unknown protocol {scheme!r}; {expect}")
    if scheme == "inproc":
        return scheme, rest, None
    host, colon, port = rest.rpartition(":")
    host = host.strip("[]")
    if not colon or not host or not port.isdigit() or not 0 < int(port) < 65536 or any(c.isspace() for c in rest):
        raise CampaignError(f"--scheduler {address!r}: not an address; {expect}")
    return scheme, host, int(port)


def probe_dask_port(address: str, host: str, port: int, timeout: float) -> None:
    """A Dask server writes its handshake as soon as a connection is accepted: refuse a port that does not."""
    try:
        with socket.create_connection((host, port), timeout=timeout) as s:
            s.settimeout(timeout)
            try:
                data = s.recv(4096)
            except socket.timeout:
                data = None
    except socket.timeout:
        raise CampaignError(f"--scheduler {address}: cannot connect within {timeout:g} s") from None
    except OSError as exc:
        raise CampaignError(f"--scheduler {address}: cannot connect ({exc.strerror or exc})") from None
    if data is None:
        raise CampaignError(f"--scheduler {address}: the port answers but sent no Dask handshake within "
                            f"{timeout:g} s: not a Dask scheduler")
    if not data or not (b"compression" in data or b"pickle-protocol" in data or b"python" in data):
        raise CampaignError(f"--scheduler {address}: the port answers but not as a Dask scheduler "
                            f"(first bytes {data[:24]!r})")
