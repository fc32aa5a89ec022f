#!/usr/bin/env python3
"""The operator console in a real browser (docs/console.md): headless Chromium, driven by Selenium, watches the
default graph (started by the launcher, console included) fly a frozen-sun pitch commanded from the page itself.

- a command without the operator token is refused (403, shown on the page; never on the bus), so is a wrong token;
- the page loads, sim time advances, the maneuver's progress reaches 100 % and COMPLETED;
- the CRITICAL rate alarm appears on the page within 2 s wall of the monitor raising it (both polled in one loop:
  the page, and a `gnc-ground watch` started before the graph);
- Acknowledge on the page makes the alarm ACKNOWLEDGED on the bus;
- the page's alarm value is the bus's, and the decimated SSV curve keeps the worst window: its minimum equals the
  monitor's own minimum window average (the console bins by the minimum, so decimation cannot hide the violation);
- the console SIGKILLed: the launcher restarts it, the open page reconnects by itself, the view starts again from the
  flight recording (the maneuver's history with its sender, the chart from before the restart), the acknowledged
  alarm is there, and the same operator token commands again (a hold, ACCEPTED);
- the console SIGSTOPped: the clock does not wait for it (60 s of sim time fly while it is stopped), the launcher
  reports it LOST and replaces it, and the page moves again;
- the browser logged no error other than the refused requests (and the reconnection).
A screenshot of each state is kept in --artifacts (look at them).
Usage: test_console.py CASE --bin-dir DIR --repo DIR --artifacts DIR      (case: browser_frozen_sun)
"""
import json
import math
import os
import signal
import sys
import time
import urllib.error
import urllib.request

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "graph"))
import graph_harness as g  # noqa: E402
from graph_harness import check, log  # noqa: E402

from selenium import webdriver  # noqa: E402
from selenium.webdriver.chrome.service import Service  # noqa: E402
from selenium.webdriver.common import utils as selenium_utils  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402
from selenium.webdriver.support.ui import Select  # noqa: E402

CONSOLE_DOMAINS = {"browser_frozen_sun": 60}
g.DOMAINS.update(CONSOLE_DOMAINS)
ARTIFACTS = None


def console_url(c):
    """The operator's address (with its token) the console wrote into the state directory."""
    path = os.path.join(c.log_dir, "state", "console.url")
    url = c.wait_for("the console's console.url", lambda: open(path).read().strip() if os.path.exists(path) else None, 30)
    check(oct(os.stat(path).st_mode & 0o777) == "0o600", f"{path} is readable by others: {oct(os.stat(path).st_mode)}")
    base, token = url.split("#token=")
    check(base == f"http://127.0.0.1:{8000 + c.domain}/", f"console at {base}, expected port 8000 + domain")
    return base, token


def post(base, body, token=None):
    req = urllib.request.Request(base + "api/command", data=json.dumps(body).encode(), method="POST",
                                 headers={"Content-Type": "application/json", **({"Authorization": f"Bearer {token}"} if token else {})})
    try:
        with urllib.request.urlopen(req, timeout=10) as res:
            return res.status, json.loads(res.read())
    except urllib.error.HTTPError as e:
        return e.code, json.loads(e.read())


class LoopbackService(Service):
    """chromedriver reached at 127.0.0.1: Selenium 4.8 says 'localhost', which a minimal root without /etc/hosts (a
    debootstrapped Debian 12) cannot resolve -- seen there as "Can not connect to the Service"."""
    @property
    def service_url(self):
        return f"http://127.0.0.1:{self.port}"

    def is_connectable(self):
        return selenium_utils.is_connectable(self.port, "127.0.0.1")


def browser():
    opts = webdriver.ChromeOptions()
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1600,1500"):
        opts.add_argument(a)
    opts.binary_location = "/usr/bin/chromium"
    opts.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    return webdriver.Chrome(service=LoopbackService("/usr/bin/chromedriver"), options=opts)


def shot(driver, name):
    path = os.path.join(ARTIFACTS, f"console-{name}.png")
    driver.save_screenshot(path)
    log(f"screenshot {path}")


def attr(driver, css, name):
    found = driver.find_elements(By.CSS_SELECTOR, css)
    return found[0].get_attribute(name) if found else None


def wait_page(c, what, probe, timeout):
    return c.wait_for(f"the page: {what}", probe, timeout)


def case_browser_frozen_sun(c):
    o = c.orbit
    c.with_console = True
    w = c.watch()
    t_graph_started = time.monotonic()
    # The clock starts 25 min of sim before the first eclipse exit, the flight's start: the page's checks before the
    # command take ~10-20 s wall, i.e. up to ~1000 s of sim on a fast machine.
    exit_t = math.ceil(o.noon_to_exit_s * 10) / 10 + 0.1
    t_clock_start = exit_t - 1500.0
    c.start_graph(graph=c.graph_starting_at(t_clock_start))
    w.wait_sim_time(5.0, 60)
    base, token = console_url(c)

    # Refused without the credential: directly, with a wrong token, and from the page opened without one.
    status, body = post(base, {"kind": "hold"})
    check(status == 403 and "no operator token" in body["error"], f"no token: {status} {body}")
    status, body = post(base, {"kind": "hold"}, token="0" * len(token))
    check(status == 403 and "wrong operator token" in body["error"], f"wrong token: {status} {body}")
    status, body = post(base, {"kind": "maneuver", "to": "ypr:0,160,0"}, token=token)
    check(status == 400 and "duration_min" in body["error"], f"a maneuver without a duration: {status} {body}")
    driver = browser()
    try:
        driver.get(base)
        wait_page(c, "live", lambda: driver.find_element(By.ID, "connection").text.strip() == "live" or None, 30)
        driver.find_element(By.ID, "hold-send").click()
        refused = wait_page(c, "the refused hold", lambda: (lambda el: el.text if "403" in el.text else None)(
            driver.find_element(By.ID, "command-status")), 15)
        check("refused" in driver.find_element(By.ID, "command-status").get_attribute("class"), "the refusal is not marked refused")
        log(f"the page without the token: {refused!r}")
        shot(driver, "1-refused-without-token")

        # With the token: the page is live and sim time advances.
        driver.get(base + "#token=" + token)
        driver.refresh()
        wait_page(c, "live", lambda: driver.find_element(By.ID, "connection").text.strip() == "live" or None, 30)
        t1 = float(wait_page(c, "sim time", lambda: attr(driver, "#sim-time", "data-t-s") or None, 30))
        t2 = float(wait_page(c, "sim time advancing", lambda: (lambda t: t if t and float(t) > t1 + 10 else None)(
            attr(driver, "#sim-time", "data-t-s")), 30))
        log(f"sim time on the page: {t1:.1f} -> {t2:.1f} s")
        check("#token" not in driver.current_url, f"the token stays in the visible address: {driver.current_url}")
        shot(driver, "2-loaded")

        # The frozen-sun pitch commanded from the page: 40 min from eclipse exit, so it is all sunlit.
        entry = o.period_s + o.noon_to_entry_s
        to = driver.find_element(By.ID, "maneuver-to")
        to.clear()
        to.send_keys("ypr:0,160,0")
        Select(driver.find_element(By.ID, "maneuver-algorithm")).select_by_value("eigenaxis")
        for field, value in (("maneuver-duration", "40"), ("maneuver-start", f"t={exit_t:.1f}")):
            el = driver.find_element(By.ID, field)
            el.clear()
            el.send_keys(value)
        if not driver.find_element(By.ID, "maneuver-accept-ssv").is_selected():
            driver.find_element(By.ID, "maneuver-accept-ssv").click()
        driver.find_element(By.ID, "maneuver-send").click()
        accepted = wait_page(c, "202 for the maneuver", lambda: (lambda el: el.text if "202" in el.text else None)(
            driver.find_element(By.ID, "command-status")), 20)
        cmd = next(word for word in accepted.replace(":", " ").split() if word.startswith("console-"))
        log(f"the page sent {cmd}: {accepted!r}")
        w.wait_ack(cmd, "EXECUTING", 200)
        row = f'#commands tbody tr[data-command-id="{cmd}"]'
        wait_page(c, "the command in the history", lambda: attr(driver, row, "data-state") in ("EXECUTING", "COMPLETED") or None, 10)
        sender = driver.find_element(By.CSS_SELECTOR, row).text
        check("ground-operator" in sender, f"the history does not show the operator as the sender: {sender!r}")
        check(not [e for e in w.events("ack") if e["command_id"] not in (cmd,) and e["command_id"].startswith("console-")],
              "a refused request reached the bus")

        # The CRITICAL alarm: on the bus (watch) and on the page, polled in one loop.
        seen = {}
        deadline = time.monotonic() + 330
        alarm = None
        while time.monotonic() < deadline and not ("page" in seen and "bus" in seen):
            now = time.monotonic()
            if "bus" not in seen:
                alarm = next((e for e in w.events("alarm") if not e["predicted"] and e["kind"] == "rate" and e["severity"] == "CRITICAL"
                              and e["state"] == "RAISED" and e["maneuver_id"] == cmd), None)
                if alarm:
                    seen["bus"] = now
            if "page" not in seen:
                # The monitor names an actual rate alarm rate-<maneuver>-t<time> (a dwell alarm may come with it)
                ids = [r.get_attribute("data-alarm-id") for r in driver.find_elements(
                    By.CSS_SELECTOR, '#alarms tbody tr[data-severity="CRITICAL"][data-predicted="false"]')]
                rate_ids = [i for i in ids if i.startswith(f"rate-{cmd}")]
                if rate_ids:
                    seen["page"] = now
                    page_alarm_id = rate_ids[0]
            time.sleep(0.1)
        check(alarm is not None and "page" in seen, f"the CRITICAL alarm: bus {alarm is not None}, page {'page' in seen}")
        check(page_alarm_id == alarm["alarm_id"], f"the page shows {page_alarm_id}, the bus {alarm['alarm_id']}")
        lag = seen["page"] - seen["bus"]
        log(f"CRITICAL {alarm['alarm_id']} raised at t={alarm['raised_t_s']} s: on the page {lag:+.2f} s wall after the watch")
        check(lag <= 2.0, f"the alarm reached the page {lag:.2f} s after the bus (limit 2 s)")
        check(o.noon_to_exit_s <= alarm["raised_t_s"] <= entry, f"the alarm at t={alarm['raised_t_s']} s is not in the sunlit part")
        shot(driver, "3-critical-alarm")

        # Acknowledge on the page -> ACKNOWLEDGED on the bus.
        arow = f'#alarms tbody tr[data-alarm-id="{alarm["alarm_id"]}"]'
        driver.find_element(By.CSS_SELECTOR, arow + " button.ack-button").click()
        acked = w.wait(f"ACKNOWLEDGED of {alarm['alarm_id']} on the bus", lambda ev: next(
            (e for e in ev if e.get("event") == "alarm" and e["alarm_id"] == alarm["alarm_id"] and e["state"] == "ACKNOWLEDGED"), None), 30)
        wait_page(c, "the alarm ACKNOWLEDGED", lambda: attr(driver, arow, "data-state") == "ACKNOWLEDGED" or None, 10)
        log(f"acknowledged from the page: on the bus at t={acked['t_s']} s")
        shot(driver, "4-acknowledged")

        # The maneuver to its end: 100 % and COMPLETED on the page.
        w.wait_ack(cmd, "COMPLETED", 240)
        wait_page(c, "100 %", lambda: attr(driver, "#maneuver-percent", "data-percent") and
                  float(attr(driver, "#maneuver-percent", "data-percent")) >= 100.0 or None, 15)
        wait_page(c, "COMPLETED", lambda: "COMPLETED" in driver.find_element(By.ID, "maneuver-phase").text or None, 15)
        shot(driver, "5-completed")

        # The page's numbers are the bus's: the alarm's final value, and the curve's worst window.
        state = json.loads(urllib.request.urlopen(base + "api/state", timeout=10).read())
        final = [e for e in w.events("alarm") if e["alarm_id"] == alarm["alarm_id"]][-1]
        shown = next(a for a in state["alarms"] if a["alarm_id"] == alarm["alarm_id"])
        check(abs(shown["value"] - final["value"]) < 1e-9, f"alarm value {shown['value']} on the page, {final['value']} on the bus")
        window = [p[2] for p in state["series"] if p[2] is not None]
        monitor_min = state["ssv"]["min_window_avg_deg_per_min"]
        check(window and abs(min(window) - monitor_min) < 1e-9,
              f"decimated curve minimum {min(window) if window else None} vs the monitor's {monitor_min}")
        # A chart point closes when its bin spans 5 sim s or 0.25 wall s (common/console/console_model.hpp), so the
        # console's points are at most sim span / 5 + its wall lifetime / 0.25 (+1 open). The wall term matters when a
        # loaded machine runs the sim below 20 sim s per wall s; undecimated, it would carry every control-rate (>= 1 Hz) sample.
        sim_span = state["sim"]["t_s"] - t_clock_start
        wall_span = time.monotonic() - t_graph_started
        bound = sim_span / 5.0 + wall_span / 0.25 + 2
        check(len(state["series"]) <= bound and len(state["series"]) < sim_span / 2.0,
              f"{len(state['series'])} chart points for {sim_span:.0f} s of sim in {wall_span:.0f} wall s "
              f"(bound {bound:.0f}): not decimated")
        log(f"{len(state['series'])} chart points for {sim_span:.0f} sim s; curve minimum {min(window):.4f} deg/min = monitor's")
        # The bad day: the console SIGKILLed. The launcher restarts it; the open page reconnects by itself (its sim time
        # moves again), the alarms come back from the bus's durable history, and the operator's token still commands.
        old = c.pids()["console"]
        t_kill = float(attr(driver, "#sim-time", "data-t-s"))
        os.kill(old, signal.SIGKILL)
        new = c.wait_for("a new console pid", lambda: (lambda p: p if p not in (None, old) else None)(c.pids().get("console")), 30)
        wait_page(c, "sim time moving again after the restart", lambda: float(attr(driver, "#sim-time", "data-t-s")) > t_kill + 60 or None, 60)
        wait_page(c, "the acknowledged alarm after the restart", lambda: attr(driver, arow, "data-state") == "ACKNOWLEDGED" or None, 20)
        # ...and the view starts from the flight recording: the maneuver's history entry with its sender, the chart
        # from before the restart.
        state = json.loads(urllib.request.urlopen(base + "api/state", timeout=10).read())
        entry = next((e for e in state["commands"] if e["command_id"] == cmd), None)
        check(entry and entry["kind"] == "MANEUVER" and "ground-operator" in entry["sender"] and entry["state"] == "COMPLETED",
              f"the restarted console's history of {cmd}: {entry}")
        check(state["series"] and state["series"][0][0] < exit_t, f"the restarted console's chart starts at "
              f"t={state['series'][0][0] if state['series'] else None} s, not before the maneuver (t={exit_t} s)")
        driver.find_element(By.ID, "hold-attitude").clear()
        before = set(e["command_id"] for e in w.events("ack"))
        driver.find_element(By.ID, "hold-send").click()
        held = wait_page(c, "202 for the hold after the restart", lambda: (lambda el: el.text if "202" in el.text and "hold" in el.text else None)(
            driver.find_element(By.ID, "command-status")), 20)
        hold_id = next(word for word in held.replace(":", " ").split() if word.startswith("console-"))
        check(hold_id not in before, f"{hold_id} was seen before")
        w.wait_ack(hold_id, "ACCEPTED", 30)
        log(f"console SIGKILLed (pid {old} -> {new}): the page reconnected, and the same token commanded {hold_id}")
        shot(driver, "6-after-console-restart")
        # The other bad day: the console SIGSTOPped (hung). Nothing waits for an observer, so the clock runs on while
        # it is stopped; the launcher sees it LOST, SIGKILLs it and starts another; the page comes back by itself.
        stopped = c.pids()["console"]
        t_stop = w.events("attitude")[-1]["t_s"]
        os.kill(stopped, signal.SIGSTOP)
        t_stop_wall = time.monotonic()

        def ran_while_stopped():
            if not g.alive(stopped):   # SIGKILLed by the launcher before the clock got that far
                return "replaced first"
            return "ran" if w.events("attitude")[-1]["t_s"] >= t_stop + 60.0 else None
        outcome = c.wait_for("60 s of sim time while the console is stopped", ran_while_stopped, 30)
        ran_s = time.monotonic() - t_stop_wall
        check(outcome == "ran", f"the clock did not fly 60 s of sim time while the console (pid {stopped}) was stopped")
        replaced = c.wait_for("the hung console replaced", lambda: (lambda p: p if p not in (None, stopped) else None)(
            c.pids().get("console")), 40)
        check("console liveliness lost" in c.launcher_output(), "the launcher did not report the stopped console LOST")
        t_back = float(attr(driver, "#sim-time", "data-t-s"))
        wait_page(c, "sim time moving after the hung console's replacement",
                  lambda: float(attr(driver, "#sim-time", "data-t-s")) > t_back + 60 or None, 60)
        log(f"console SIGSTOPped (pid {stopped}): 60 s of sim time flew in {ran_s:.1f} s wall while it was stopped; "
            f"replaced by pid {replaced}; the page moves again")
        errors = [e for e in driver.get_log("browser") if e["level"] == "SEVERE" and "status of 403" not in e["message"]
                  and "status of 400" not in e["message"] and "api/events" not in e["message"]]
        check(not errors, f"browser errors: {errors[:3]}")
    finally:
        driver.quit()
    c.stop_graph()


def main():
    global ARTIFACTS
    if "--artifacts" in sys.argv:
        i = sys.argv.index("--artifacts")
        ARTIFACTS = sys.argv[i + 1]
        del sys.argv[i:i + 2]
    ARTIFACTS = os.path.abspath(ARTIFACTS or ".")
    os.makedirs(ARTIFACTS, exist_ok=True)
    g.run_case({"browser_frozen_sun": case_browser_frozen_sun}, lambda case: 420, __doc__)


if __name__ == "__main__":
    main()
