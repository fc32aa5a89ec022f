#!/usr/bin/env python3
"""Discovery through Fast DDS discovery servers across two hosts, shown with two network namespaces.

The test makes a "flight" and a "ground" namespace joined by a veth pair (addresses inside the namespaces only), runs
the primary discovery server (`fast-discovery-server`, what `fastdds discovery` runs) in the flight namespace and the
backup in the ground one, a service in the flight namespace and gnc-ground in the ground one, all clients of both
servers (--discovery-server, docs/deployment.md). Cases:
  relay     gnc-ground on the ground host sees the flight service's liveliness through the servers; with the primary
            server SIGKILLed, a new gnc-ground still finds it through the backup
  secured   a secured participant given a discovery server exits 2 saying it needs --insecure (Fast DDS 2.9.1 cannot
            authenticate through a discovery server), instead of running deaf

Needs root (ip netns). Everything it starts and makes is removed whatever happens.
Usage: test_discovery_server.py CASE --bin-dir DIR --domain N      Standard library only.
"""
import argparse
import json
import os
import signal
import subprocess
import sys
import tempfile
import time

from netns import TwoHosts, check  # noqa: E402  (this directory)

PORT = 11811


def server_addresses(hosts):
    """The primary (flight host) and backup (ground host) servers, in server-id order."""
    return [f"{hosts.addr['flight']}:{PORT}", f"{hosts.addr['ground']}:{PORT}"]


def server_profile(path, server_id, address):
    """A discovery server's participant profile: SERVER under Fast DDS's default prefix of its id (what its
    clients expect), listening on its host's address only, UDP only."""
    with open(path, "w") as f:
        f.write(f"""<?xml version="1.0" encoding="UTF-8"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <transport_descriptors><transport_descriptor><transport_id>udp</transport_id><type>UDPv4</type>
    <interfaceWhiteList><address>{address}</address></interfaceWhiteList></transport_descriptor></transport_descriptors>
  <participant profile_name="discovery-server-{server_id}" is_default_profile="true"><rtps>
    <prefix>44.53.{server_id:02x}.5f.45.50.52.4f.53.49.4d.41</prefix>
    <userTransports><transport_id>udp</transport_id></userTransports><useBuiltinTransports>false</useBuiltinTransports>
    <builtin><discovery_config><discoveryProtocol>SERVER</discoveryProtocol></discovery_config>
      <metatrafficUnicastLocatorList><locator><udpv4><address>{address}</address><port>{PORT}</port></udpv4></locator>
      </metatrafficUnicastLocatorList></builtin>
  </rtps></participant></profiles></dds>
""")


def heard(hosts, a, tmp, tag, timeout_s=20):
    """The services whose liveliness a new gnc-ground participant on the ground host hears within timeout_s."""
    out = os.path.join(tmp, f"watch-{tag}.log")
    with open(out, "wb") as log:
        watch = hosts.start("ground", [f"{a.bin_dir}/gnc-ground", "--insecure", "--domain", str(a.domain),
                                       "--udp-interface", hosts.addr["ground"],
                                       *sum((["--discovery-server", s] for s in server_addresses(hosts)), []),
                                       "watch", "--liveliness", "--json"], log)
        deadline, found = time.monotonic() + timeout_s, set()
        while time.monotonic() < deadline and not found:
            time.sleep(0.25)
            with open(out) as f:
                found = {json.loads(line)["service"] for line in f if line.startswith("{")}
        os.killpg(watch.pid, signal.SIGINT)
        watch.wait(timeout=10)
    return found


def case_relay(a, tmp):
    with TwoHosts() as hosts:
        servers = []
        for server_id, host in enumerate(("flight", "ground")):
            profile = os.path.join(tmp, f"server{server_id}.xml")
            server_profile(profile, server_id, hosts.addr[host])
            servers.append(hosts.start(host, ["fast-discovery-server", "-x", profile],
                                       open(os.path.join(tmp, f"server{server_id}.log"), "wb")))
        service = hosts.start("flight", [f"{a.bin_dir}/gnc-rendezvous-planner", "--insecure", "--domain", str(a.domain),
                                         "--udp-interface", hosts.addr["flight"],
                                         *sum((["--discovery-server", s] for s in server_addresses(hosts)), [])],
                              open(os.path.join(tmp, "rendezvous.log"), "wb"))
        check("gnc-rendezvous-planner" in heard(hosts, a, tmp, "both"), "the ground host never heard the flight service")
        os.killpg(servers[0].pid, signal.SIGKILL)
        servers[0].wait()
        check("gnc-rendezvous-planner" in heard(hosts, a, tmp, "backup"),
              "with the primary server killed, a new ground participant never found the flight service (backup)")
        check(service.poll() is None, "the flight service ended")
        print("relay: heard through both servers, then through the backup alone")


def case_secured(a, tmp):
    env = dict(os.environ, GNC_PKI_DIR=os.path.join(tmp, "no-pki"))
    r = subprocess.run([f"{a.bin_dir}/gnc-rendezvous-planner", "--domain", str(a.domain),
                        "--discovery-server", f"127.0.0.1:{PORT}"], capture_output=True, text=True, timeout=30, env=env)
    check(r.returncode == 2, f"exit {r.returncode}, expected 2:\n{r.stderr}")
    check("--insecure" in r.stderr and "discovery server" in r.stderr, f"no reason given:\n{r.stderr}")
    print("secured:", r.stderr.strip().splitlines()[-1])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("case", choices=["relay", "secured"])
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--domain", type=int, required=True)
    a = ap.parse_args()
    with tempfile.TemporaryDirectory(prefix=f"gnc-multihost-{a.case}-") as tmp:
        {"relay": case_relay, "secured": case_secured}[a.case](a, tmp)
    return 0


if __name__ == "__main__":
    sys.exit(main())
