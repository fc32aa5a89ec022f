"""Helpers of the gnc-rendezvous-planner tests: the last JSON reply of gnc-ground, and a process's children (the
planner runs each computation in a child process)."""
import json
import os


def reply(text):
    """The last JSON line gnc-ground printed, or {}."""
    lines = [l for l in (text or "").strip().splitlines() if l.startswith("{")]
    return json.loads(lines[-1]) if lines else {}


def children_of(pid):
    """The pids whose parent is `pid`."""
    out = []
    for d in os.listdir("/proc"):
        if d.isdigit():
            try:
                with open(f"/proc/{d}/stat") as f:
                    if int(f.read().rsplit(")", 1)[1].split()[1]) == pid:
                        out.append(int(d))
            except (OSError, ValueError, IndexError):
                pass
    return out
