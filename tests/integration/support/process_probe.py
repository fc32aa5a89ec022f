"""What the processes of a failed test were doing: which threads were on the CPU during the last seconds, and where
(their stacks, through gdb). A stalled graph whose processes all sleep is a lost message; one whose clock master
spins is a livelock, and the stacks of the spinning threads say in which code."""
import os
import re
import shutil
import subprocess
import time


def thread_ticks(pid):
    """{tid: (name, state, utime + stime ticks)} of the threads of `pid` (empty when it is gone)."""
    out = {}
    try:
        tids = os.listdir(f"/proc/{pid}/task")
    except OSError:
        return out
    for tid in tids:
        try:
            with open(f"/proc/{pid}/task/{tid}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        fields = stat[stat.rfind(")") + 2:].split()
        out[int(tid)] = (stat[stat.index("(") + 1:stat.rfind(")")], fields[0], int(fields[11]) + int(fields[12]))
    return out


def spinning_threads(pids, window_s=2.0, min_share=0.3):
    """[(pid, tid, name, share of one CPU)] of the threads that used at least min_share of a CPU over window_s."""
    hz = os.sysconf("SC_CLK_TCK")
    before = {pid: thread_ticks(pid) for pid in pids}
    time.sleep(window_s)
    out = []
    for pid in pids:
        for tid, (name, _state, ticks) in thread_ticks(pid).items():
            if tid in before[pid]:
                share = (ticks - before[pid][tid][2]) / (hz * window_s)
                if share >= min_share:
                    out.append((pid, tid, name, share))
    return out


def thread_stacks(pid, tids, save_to=None, frames=14):
    """{tid: [frame lines]} of the given threads of `pid`, from `gdb -batch` (the whole output saved to save_to)."""
    if not shutil.which("gdb"):
        return {tid: ["(gdb not installed)"] for tid in tids}
    try:
        res = subprocess.run(["gdb", "-batch", "-nx", "-p", str(pid), "-ex", "set pagination off",
                              "-ex", f"thread apply all bt {frames}"], capture_output=True, text=True, timeout=60)
        text = res.stdout
    except (subprocess.TimeoutExpired, OSError) as e:
        return {tid: [f"(gdb failed: {e})"] for tid in tids}
    if save_to:
        with open(save_to, "w") as f:
            f.write(text)
    stacks, current = {}, None
    for line in text.splitlines():
        m = re.match(r"Thread \d+ \(.*LWP (\d+)\)", line)
        if m:
            current = int(m.group(1))
            stacks[current] = []
        elif current is not None and line.startswith("#"):
            stacks[current].append(re.sub(r"\s+", " ", line)[:180])
    return {tid: stacks.get(tid, ["(no stack)"]) for tid in tids}


def describe_spinning(pids, save_dir, log):
    """Logs each thread that spun over the last 2 s with its stack; the full gdb output goes to save_dir."""
    spinning = spinning_threads(pids)
    if not spinning:
        log("no thread of the test's processes was on the CPU over the last 2 s")
        return
    by_pid = {}
    for pid, tid, name, share in spinning:
        by_pid.setdefault(pid, []).append((tid, name, share))
    for pid, threads in by_pid.items():
        stacks = thread_stacks(pid, [t[0] for t in threads], os.path.join(save_dir, f"stacks-{pid}.txt"))
        for tid, name, share in threads:
            log(f"spinning: pid {pid} thread {tid} ({name}) at {share:.0%} of a CPU:")
            for frame in stacks[tid]:
                log(f"    {frame}")
