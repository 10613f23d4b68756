"""Which Host names the server answers, and whether it needs a token: its guards, from the
address it listens on.

On loopback, only loopback names are answered (a DNS name rebound to 127.0.0.1 is not) and no
token is needed: only this machine can connect. Off loopback, the Host names are those given
(`--allow-host`) or, by default, this machine's own names and addresses, and every request
must carry a random token, printed at start in the server's address."""

from __future__ import annotations

import ipaddress
import secrets
import socket
import struct
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

LOOPBACK_NAMES = frozenset({"localhost", "127.0.0.1", "::1"})
_SIOCGIFADDR = 0x8915  # Linux: the IPv4 address of an interface
_IF_INET6 = Path("/proc/net/if_inet6")  # Linux: the IPv6 addresses of the interfaces


@dataclass(frozen=True)
class Protection:
    """The guards of a server: the Host names it answers, and the token every request must
    carry (None on loopback)."""

    hosts: frozenset[str]
    token: str | None

    @property
    def loopback(self) -> bool:
        return self.token is None


def protection(host: str, allow_hosts: Iterable[str] = ()) -> Protection:
    """The guards for listening on `host`. Loopback names are always answered, and `host`
    itself unless it is a wildcard (0.0.0.0, ::); then, off loopback, the `allow_hosts`, or
    if none are given this machine's own names and addresses, and a new token is made."""
    given = {normal_host(h) for h in allow_hosts}
    hosts = set(LOOPBACK_NAMES) | given
    if not is_wildcard(host):
        hosts.add(normal_host(host))
    if is_loopback(host):
        return Protection(frozenset(hosts), None)
    if not given:
        hosts |= machine_names()
    return Protection(frozenset(hosts), secrets.token_urlsafe(24))


def normal_host(name: str) -> str:
    """A host name or address as the Host check compares them: lower case, without brackets
    or a final dot, an IP address in its canonical form ("::0001" -> "::1")."""
    name = name.strip().strip("[]").rstrip(".").lower()
    try:
        return str(ipaddress.ip_address(name))
    except ValueError:
        return name


def is_loopback(host: str) -> bool:
    if host.lower() == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False


def is_wildcard(host: str) -> bool:
    """Whether listening on `host` means every address of the machine."""
    try:
        return ipaddress.ip_address(host.strip("[]")).is_unspecified
    except ValueError:
        return host == ""


def machine_names() -> set[str]:
    """This machine's own names and addresses, found without the network: its host name, its
    fully qualified name, and the addresses of its interfaces (on Linux)."""
    names = {socket.gethostname(), socket.getfqdn()}
    names |= _ipv4_addresses() | _ipv6_addresses()
    return {normal_host(n) for n in names if n}


def _ipv4_addresses() -> set[str]:
    try:
        import fcntl
    except ImportError:  # not a Unix
        return set()
    found = set()
    try:
        interfaces = socket.if_nameindex()
    except OSError:
        return set()
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:  # never connected or used
        for _, name in interfaces:
            request = struct.pack("256s", name.encode()[:15])
            try:
                answer = fcntl.ioctl(s.fileno(), _SIOCGIFADDR, request)
            except OSError:  # no IPv4 address, or not Linux
                continue
            found.add(socket.inet_ntoa(answer[20:24]))
    return found


def _ipv6_addresses() -> set[str]:
    try:
        lines = _IF_INET6.read_text(encoding="ascii").splitlines()
    except (OSError, UnicodeDecodeError):
        return set()
    found = set()
    for line in lines:
        try:
            found.add(str(ipaddress.IPv6Address(int(line.split()[0], 16))))
        except (IndexError, ValueError):
            continue
    return found
