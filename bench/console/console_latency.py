#!/usr/bin/env python3
"""console_latency: how late the operator console's live stream reaches a browser, and what the page costs it.

Starts the default graph (console included) on a private domain with the clock paced at --time-scale (default 100,
i.e. 100x real time), opens the console in headless Chromium, and for --seconds wall seconds records
  - every ephemeris/state sample as `gnc-ground echo` receives it (wall time of the line, sim time), and
  - every SSE message as the page receives it (an EventSource of its own in the page: Date.now(), sim time);
the latency of a message is its arrival in the browser minus the arrival at the echo of the ephemeris sample it
shows (same host, same clock). The console publishes every 250 ms, so up to 250 ms of it is the batching.
The page's cost: Chromium's main-thread task time (DevTools Performance.getMetrics TaskDuration) per wall second,
and the CPU time of every Chromium process (from /proc) per wall second, over the same window.
Usage: console_latency.py [--bin-dir build/bin] [--domain 101] [--time-scale 100] [--seconds 30]
"""
import argparse
import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import threading
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.realpath(__file__))))
CLK_TCK = os.sysconf("SC_CLK_TCK")


def chromium_cpu_s():
    total = 0
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open(f"/proc/{pid}/stat") as f:
                stat = f.read()
        except OSError:
            continue
        name = stat[stat.index("(") + 1:stat.rfind(")")]
        if "chrom" in name:
            fields = stat[stat.rfind(")") + 2:].split()
            total += int(fields[11]) + int(fields[12])
    return total / CLK_TCK


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin-dir", default=os.path.join(REPO, "build", "bin"))
    ap.add_argument("--domain", type=int, default=101)
    ap.add_argument("--time-scale", type=float, default=100.0)
    ap.add_argument("--seconds", type=float, default=30.0)
    opts = ap.parse_args()
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    work = tempfile.mkdtemp(prefix="console-latency-")
    log_dir = os.path.join(work, "logs")
    launcher = subprocess.Popen([os.path.join(REPO, "deploy", "gnc-launch"), "--domain", str(opts.domain), "--bin-dir", opts.bin_dir,
                                 "--log-dir", log_dir, "--quiet", "--set", f"ephemeris.time-scale={opts.time_scale:g}"],
                                stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT, start_new_session=True)
    echo = driver = None
    try:
        url_file = os.path.join(log_dir, "state", "console.url")
        for _ in range(300):
            if os.path.exists(url_file):
                break
            time.sleep(0.1)
        base = open(url_file).read().split("#")[0]
        echo_times = {}

        echo = subprocess.Popen([os.path.join(opts.bin_dir, "gnc-ground"), "--domain", str(opts.domain), "--json", "echo",
                                 "ephemeris/state", "--duration-s", str(opts.seconds + 30)], stdout=subprocess.PIPE, text=True)

        def read_echo():
            for line in echo.stdout:
                now = time.time()
                try:
                    t = json.loads(line)["t_s"]
                except (ValueError, KeyError):
                    continue
                echo_times.setdefault(round(t, 1), now)
        threading.Thread(target=read_echo, daemon=True).start()

        o = webdriver.ChromeOptions()
        for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1600,1400"):
            o.add_argument(a)
        o.binary_location = "/usr/bin/chromium"
        driver = webdriver.Chrome(service=Service("/usr/bin/chromedriver"), options=o)
        driver.get(base)
        time.sleep(5)  # the page's first snapshot, the echo matched
        driver.execute_script("""
            window.benchArrivals = [];
            const es = new EventSource('/api/events');
            const on = e => { const s = JSON.parse(e.data).sim; if (s && s.t_s !== null) window.benchArrivals.push([Date.now(), s.t_s]); };
            es.addEventListener('snapshot', on); es.addEventListener('update', on);""")
        driver.execute_cdp_cmd("Performance.enable", {})
        m0 = {m["name"]: m["value"] for m in driver.execute_cdp_cmd("Performance.getMetrics", {})["metrics"]}
        c0, w0 = chromium_cpu_s(), time.monotonic()
        time.sleep(opts.seconds)
        m1 = {m["name"]: m["value"] for m in driver.execute_cdp_cmd("Performance.getMetrics", {})["metrics"]}
        c1, wall = chromium_cpu_s(), time.monotonic() - w0
        arrivals = driver.execute_script("return window.benchArrivals")
        lat = sorted(ms / 1000.0 - echo_times[round(t, 1)] for ms, t in arrivals if round(t, 1) in echo_times)
        if len(lat) < 10:
            sys.exit(f"console_latency: only {len(lat)} messages matched an echoed sample")
        p = lambda q: lat[min(len(lat) - 1, int(q * len(lat)))]  # noqa: E731
        result = {"time_scale": opts.time_scale, "messages": len(arrivals), "matched": len(lat),
                  "latency_ms": {"median": round(1000 * statistics.median(lat), 1), "p90": round(1000 * p(0.9), 1),
                                 "p99": round(1000 * p(0.99), 1), "max": round(1000 * lat[-1], 1)},
                  "page_main_thread_task_s_per_s": round((m1["TaskDuration"] - m0["TaskDuration"]) / wall, 3),
                  "page_script_s_per_s": round((m1["ScriptDuration"] - m0["ScriptDuration"]) / wall, 3),
                  "chromium_cpu_s_per_s": round((c1 - c0) / wall, 3),
                  "loadavg": round(os.getloadavg()[0], 2)}
        print(json.dumps(result))
    finally:
        if driver:
            driver.quit()
        if echo and echo.poll() is None:
            echo.terminate()
        launcher.send_signal(signal.SIGTERM)
        try:
            launcher.wait(30)
        except subprocess.TimeoutExpired:
            os.killpg(launcher.pid, signal.SIGKILL)


if __name__ == "__main__":
    main()
