"""Which services of the graph run on which host, and how they reach the other hosts (gnc-launch --host).

The topology file's "hosts" section places every participant on one host; the launch names this host and gives
each host's interface address (--address HOST=IPv4). A service started here then talks UDP on this host's address
only and discovers the other hosts' participants by unicast to their addresses (bus/security.hpp), secured as on
one host. A host with "shared_memory": false runs its processes over UDP alone (one process per host side: no
peer to share memory with). Standard library only.
"""
import ipaddress
import json


class PlacementError(Exception):
    """A bad --host/--address or hosts section: one line naming what is wrong."""


class Placement:
    def __init__(self, host, participants, address, peers, shared_memory):
        self.host, self.participants = host, participants
        self.address, self.peers, self.shared_memory = address, peers, shared_memory

    def transport_args(self):
        """The options every participant started on this host gets (services and gnc-ground alike)."""
        args = ["--udp-interface", self.address]
        for peer in self.peers:
            args += ["--peer", peer]
        return args + ([] if self.shared_memory else ["--no-shared-memory"])

    def environment(self):
        """The same, for the tools a scenario runs ($GNC_UDP_INTERFACE, $GNC_PEERS: bus/security.hpp)."""
        return {"GNC_UDP_INTERFACE": self.address, "GNC_PEERS": ";".join(self.peers)}


def parse_addresses(items):
    """['flight=10.0.0.1', ...] -> {'flight': '10.0.0.1', ...}."""
    addresses = {}
    for item in items:
        host, sep, address = item.partition("=")
        if not sep or not host:
            raise PlacementError(f"--address {item!r}: expected HOST=IPv4, e.g. flight=10.0.0.1")
        try:
            ipaddress.IPv4Address(address)
        except ValueError:
            raise PlacementError(f"--address {item!r}: {address!r} is not an IPv4 address") from None
        if host in addresses:
            raise PlacementError(f"--address: host {host!r} given twice")
        addresses[host] = address
    return addresses


def load_hosts(topology_path):
    """The topology's hosts section, checked: {host: {"participants": [...], "shared_memory": bool}}, every
    participant of the topology on exactly one host."""
    try:
        with open(topology_path, encoding="utf-8") as f:
            topo = json.load(f)
    except (OSError, ValueError) as e:
        raise PlacementError(f"{topology_path}: cannot read the topology: {e}") from None
    hosts = topo.get("hosts")
    if not isinstance(hosts, dict) or not any(isinstance(v, dict) for v in hosts.values()):
        raise PlacementError(f"{topology_path}: no 'hosts' section placing the participants on hosts")
    placed = {}
    for host, h in hosts.items():
        if host == "description":
            continue
        if not isinstance(h, dict) or not isinstance(h.get("participants"), list):
            raise PlacementError(f"{topology_path}: hosts.{host} needs a 'participants' list")
        if set(h) - {"participants", "shared_memory"} or type(h.get("shared_memory", True)) is not bool:
            raise PlacementError(f"{topology_path}: hosts.{host}: only 'participants' and 'shared_memory' (true or "
                                 "false) are allowed")
        for p in h["participants"]:
            if p not in topo.get("participants", {}):
                raise PlacementError(f"{topology_path}: hosts.{host} places unknown participant {p!r}")
            if p in placed:
                raise PlacementError(f"{topology_path}: {p!r} placed on both {placed[p]!r} and {host!r}")
            placed[p] = host
    missing = sorted(set(topo.get("participants", {})) - set(placed))
    if missing:
        raise PlacementError(f"{topology_path}: hosts places no host for {', '.join(missing)}")
    return {host: h for host, h in hosts.items() if host != "description"}


def placement(topology_path, host, address_items):
    hosts = load_hosts(topology_path)
    if host not in hosts:
        raise PlacementError(f"--host {host!r}: not a host of {topology_path} (hosts: {', '.join(hosts)})")
    addresses = parse_addresses(address_items)
    unknown = sorted(set(addresses) - set(hosts))
    if unknown:
        raise PlacementError(f"--address {unknown[0]}=...: not a host of {topology_path} (hosts: {', '.join(hosts)})")
    missing = [h for h in hosts if h not in addresses]
    if missing:
        raise PlacementError(f"--host {host}: give every host's address (--address HOST=IPv4); missing: "
                             f"{', '.join(missing)}")
    peers = [addresses[h] for h in hosts if h != host]
    if addresses[host] in peers:
        raise PlacementError(f"--address: {addresses[host]} given for two hosts")
    h = hosts[host]
    return Placement(host, set(h["participants"]), addresses[host], peers, h.get("shared_memory", True))
