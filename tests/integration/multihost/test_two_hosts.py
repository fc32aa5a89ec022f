#!/usr/bin/env python3
"""The secured service graph split over two hosts, shown with two network namespaces (netns.py).

The flight namespace runs `gnc-launch --host flight` (the topology's flight participants: the four flight services,
the recorder, the rendezvous planner when built); every gnc-ground — the background watch and each command — runs
in the ground namespace. They meet only over the veth link: DDS-Security on, UDP on each host's address, unicast
discovery to the other host (--udp-interface, --peer; docs/deployment.md). Case:
  two_hosts  lockstep rate sampled with a clean link, then with 20 % loss and 50 ms delay each way (netem): the
             ground link is not in the lockstep barrier, so the rate may not drop beyond the machine's own noise
             (netem when the kernel has it; without, the loss alone by nftables: netns.py);
             under that loss five holds are each completed and acked exactly once per service and state (a send that
             missed its service is sent again with the same id, which is executed once), and an eigenaxis maneuver
             commanded from the ground COMPLETES on the flight host.

Needs root. Run by ctest: test_two_hosts.py CASE --bin-dir DIR --repo DIR      Standard library only.
"""
import collections
import os
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, os.pardir, "graph"))
from graph_harness import DOMAINS, Case, acks_of, check, check_lifecycle, log, run_case  # noqa: E402
from netns import TwoHosts  # noqa: E402

DOMAINS["two_hosts"] = 111
WINDOW_S = 8.0            # wall seconds per lockstep-rate sample (two clean, two lossy)
LOSS_PERCENT, DELAY_MS = 20, 50
# The rate with loss over the rate without: 1 by design (no ground participant is in the barrier). Measured alone on
# the 2-core VM: 1.19, 1.04, 0.86, 0.83 -- load noise, plus the flight writers' repairs to the lossy reader. The
# bound catches the ground link entering the lockstep (the rate would collapse), not a 10 % change, which the
# closing figures report; other tests run beside this one in the suite.
MIN_RATE_RATIO = 0.6


class TwoHostCase(Case):
    def __init__(self, name, bin_dir, repo):
        super().__init__(name, bin_dir, repo)
        self.hosts = TwoHosts().__enter__()
        a = self.hosts.addr
        self.launch_prefix = self.hosts.prefix("flight")
        self.ground_prefix = self.hosts.prefix("ground")
        self.ground_transport = ["--udp-interface", a["ground"], "--peer", a["flight"]]
        # A command is deemed lost, and sent again with the same id, only after 30 s without an ack: a handshake
        # over the lossy link takes several resends.
        self.lost_after_s = 30.0
        self.flight_args = ["--host", "flight", "--address", f"flight={a['flight']}", "--address",
                            f"ground={a['ground']}"]

    def cleanup(self, failed):
        try:
            super().cleanup(failed)
        finally:
            self.hosts.__exit__(None, None, None)


def latest_sim_t(w):
    ts = [e["t_s"] for e in w.events("attitude")]
    return max(ts) if ts else 0.0


def ticks_per_s(w, window_s, rate_hz=10.0):
    t0, sim0 = time.monotonic(), latest_sim_t(w)
    time.sleep(window_s)
    return (latest_sim_t(w) - sim0) * rate_hz / (time.monotonic() - t0)


def case_two_hosts(c):
    w = c.watch()
    c.start_graph(*c.flight_args)
    launched = c.launcher_output()
    check("host flight" in launched and "console" not in [l.split()[1] for l in launched.splitlines()
                                                          if l.startswith("[launcher]") and " started " in l],
          "the flight launcher did not start the flight host's part only")
    w.wait_sim_time(5.0, 90)
    # Clean and lossy windows alternate, so that a change of the machine's load weighs on both alike.
    clean = lossy = 0.0
    for _ in range(2):
        c.hosts.clear_impairment()
        clean += ticks_per_s(w, WINDOW_S) / 2
        loss, delay = c.hosts.impair(LOSS_PERCENT, DELAY_MS)
        lossy += ticks_per_s(w, WINDOW_S) / 2
    if delay != DELAY_MS:
        log(f"WARNING: this kernel has no netem (CONFIG_NET_SCH_NETEM): {loss} % loss by nftables, no delay")
    log(f"lockstep: {clean:.0f} ticks/s with a clean ground link, {lossy:.0f} ticks/s with {loss} % loss and "
        f"{delay} ms delay each way ({lossy / clean:.2f})")
    check(clean > 0 and lossy >= MIN_RATE_RATIO * clean,
          f"the lockstep rate fell from {clean:.0f} to {lossy:.0f} ticks/s with loss on the ground link")
    holds = []
    for _ in range(5):
        cmd = c.new_id("hold")
        rc, out = c.command(w, ["hold", "--wait"], cmd, timeout_s=60)
        check(rc == 0, f"hold {cmd} exited {rc} over the lossy link")
        holds.append(cmd)
    time.sleep(2.0)  # the watch's copies of the last acks, over the same link
    for cmd in holds:
        per_state = collections.Counter((a.get("service"), a.get("state")) for a in w.acks(cmd))
        check(per_state, f"the ground watch saw no ack of {cmd}")
        dup = {k: n for k, n in per_state.items() if n > 1}
        check(not dup, f"{cmd}: acks seen more than once: {dup}")
        check(("gnc-attitude-planner", "COMPLETED") in per_state, f"{cmd}: no COMPLETED from the planner: {per_state}")
    cmd = c.new_id("eig")
    rc, out = c.command(w, ["maneuver", "--to", "-XVV", "--algorithm", "eigenaxis", "--duration-min", "30",
                            "--start", "now", "--wait"], cmd, timeout_s=300)
    check(rc == 0, f"the eigenaxis maneuver commanded from the ground host exited {rc}, expected 0 (COMPLETED)")
    check_lifecycle(acks_of(out, cmd), cmd)
    # A first send can still miss a service whose endpoints have not matched the new ground participant in time (seen about once in six commands at 20 % loss): the same id is then sent again, which the
    # services take once (they drop a duplicate id), so each command is executed exactly once -- checked above.
    log(f"{c.resends} of 6 commands needed a second send over the lossy link")
    c.hosts.clear_impairment()
    c.stop_graph()


if __name__ == "__main__":
    run_case({"two_hosts": case_two_hosts}, lambda case: 400, __doc__, case_class=TwoHostCase)
