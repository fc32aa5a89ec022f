"""Two "hosts" on this machine for the multi-host tests: a flight and a ground network namespace joined by a veth
pair, addresses inside the namespaces only, and an optional netem (loss, delay) on the link. Removed whatever happens:
deleting a namespace deletes its end of the pair, and with it the pair. Needs root (ip netns). Standard library only.
"""
import os
import signal
import subprocess
import time


def check(cond, msg):
    if not cond:
        raise AssertionError(msg)


def sh(*argv):
    r = subprocess.run(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    check(r.returncode == 0, f"{' '.join(argv)}: exit {r.returncode}: {r.stderr.strip()}")


class TwoHosts:
    """Namespaces <tag>-f and <tag>-g, veth <tag>f/<tag>g, 10.201.<k>.1 (flight) and .2 (ground)."""

    def __init__(self):
        pid = os.getpid()
        self.tag = f"gnc{pid % 100000}"
        k = pid % 250 + 1
        self.ns = {"flight": self.tag + "-f", "ground": self.tag + "-g"}
        self.addr = {"flight": f"10.201.{k}.1", "ground": f"10.201.{k}.2"}
        self.procs = []

    def __enter__(self):
        try:
            for host in ("flight", "ground"):
                sh("ip", "netns", "add", self.ns[host])
                sh(*self.prefix(host), "ip", "link", "set", "lo", "up")
            sh("ip", "link", "add", self.tag + "f", "netns", self.ns["flight"], "type", "veth",
               "peer", "name", self.tag + "g", "netns", self.ns["ground"])
            for host, dev in (("flight", self.tag + "f"), ("ground", self.tag + "g")):
                sh(*self.prefix(host), "ip", "addr", "add", self.addr[host] + "/24", "dev", dev)
                sh(*self.prefix(host), "ip", "link", "set", dev, "up")
            self.wait_carrier()
        except BaseException:
            self.__exit__(None, None, None)
            raise
        return self

    def wait_carrier(self, timeout_s=10):
        """Until both ends are up with carrier: Fast DDS skips an interface that is not yet running."""
        deadline = time.monotonic() + timeout_s
        while True:
            states = [subprocess.run([*self.prefix(h), "ip", "-o", "link", "show", "dev", self.tag + h[0]],
                                     capture_output=True, text=True).stdout for h in ("flight", "ground")]
            if all("LOWER_UP" in st and "state UP" in st for st in states):
                return
            check(time.monotonic() < deadline, f"the veth pair never came up: {states}")
            time.sleep(0.05)

    def impair(self, loss_percent, delay_ms):
        """Loss and delay on both directions of the link (each end's egress). With netem (tc) when the kernel has it;
        else the loss alone, by an nftables rule (numgen random) on each end, since no other kernel facility delays
        packets. Returns what was applied: (loss %, delay ms)."""
        self.clear_impairment()
        netem = all(subprocess.run([*self.prefix(h), "tc", "qdisc", "add", "dev", self.tag + h[0], "root", "netem",
                                    "loss", f"{loss_percent}%", "delay", f"{delay_ms}ms"],
                                   capture_output=True).returncode == 0 for h in ("flight", "ground"))
        if netem:
            return loss_percent, delay_ms
        self.clear_impairment()
        for host in ("flight", "ground"):
            dev = self.tag + host[0]
            sh(*self.prefix(host), "nft", "add", "table", "inet", "gnc_link")
            sh(*self.prefix(host), "nft", "add", "chain", "inet", "gnc_link", "out",
               "{ type filter hook output priority 0; }")
            sh(*self.prefix(host), "nft", "add", "rule", "inet", "gnc_link", "out", "oifname", dev,
               "numgen", "random", "mod", "100", "<", str(loss_percent), "drop")
        return loss_percent, 0

    def clear_impairment(self):
        for host in ("flight", "ground"):
            subprocess.run([*self.prefix(host), "tc", "qdisc", "del", "dev", self.tag + host[0], "root"],
                           capture_output=True)
            subprocess.run([*self.prefix(host), "nft", "delete", "table", "inet", "gnc_link"],
                           capture_output=True)

    def prefix(self, host):
        """The argv prefix that runs a command on `host`: its network namespace only. Not `ip netns exec` (nor
        `ip -n`), which also makes a mount namespace and fails where / is not a mount point (a chroot)."""
        return ["nsenter", f"--net=/run/netns/{self.ns[host]}"]

    def __exit__(self, *exc):
        for p in self.procs:
            if p.poll() is None:
                os.killpg(p.pid, signal.SIGKILL)
            p.wait()
        for ns in self.ns.values():  # deleting a namespace deletes its end of the veth pair, and so the pair
            subprocess.run(["ip", "netns", "del", ns], stderr=subprocess.DEVNULL)

    def start(self, host, argv, log):
        p = subprocess.Popen([*self.prefix(host), *argv], stdout=log, stderr=subprocess.STDOUT,
                             stdin=subprocess.DEVNULL, start_new_session=True)
        self.procs.append(p)
        return p

    def run(self, host, argv, timeout_s, env=None):
        return subprocess.run([*self.prefix(host), *argv], capture_output=True, text=True,
                              timeout=timeout_s, stdin=subprocess.DEVNULL, env=env)
