#!/usr/bin/env python3
"""Helpers of the scenario scripts: read the events a `gnc-ground --json watch` writes (one JSON object per line)
and wait on them or summarise them. Standard library only.

  scenario_events.py await-ack   EVENTS ID [--timeout-s S]    wait for ID's COMPLETED (exit 0) or
                                                              REJECTED/FAILED/ABORTED (exit 1, reason on stderr)
  scenario_events.py await-alarm EVENTS MANEUVER_ID [--timeout-s S]
                                                              wait for an actual (not predicted) CRITICAL alarm
                                                              of that maneuver to be RAISED; prints its id
  scenario_events.py summary     EVENTS ID...                 the closing summary of the maneuvers and alarms
Exit code 3 on timeout (wall clock).
"""
import argparse
import json
import os
import sys
import time

FINAL = ("COMPLETED", "REJECTED", "FAILED", "ABORTED")


def events(path):
    out = []
    try:
        with open(path, errors="replace") as f:
            for line in f:
                try:
                    out.append(json.loads(line))
                except ValueError:
                    pass    # a line being written
    except FileNotFoundError:
        pass
    return out


def size(path):
    try:
        return os.path.getsize(path)
    except OSError:
        return 0


def poll(path, probe, timeout_s, what, silent_s=30):
    """Waits for probe(events) to return something; gives up after timeout_s, or when the watch has written
    nothing for silent_s (the graph is gone: the clock always produces attitude lines)."""
    deadline = time.monotonic() + timeout_s
    last_size, last_change = size(path), time.monotonic()
    while time.monotonic() < deadline:
        found = probe(events(path))
        if found is not None:
            return found
        time.sleep(0.3)
        if size(path) != last_size:
            last_size, last_change = size(path), time.monotonic()
        elif time.monotonic() - last_change > silent_s:
            sys.stderr.write(f"scenario: no events for {silent_s} s while waiting for {what}: is the graph down?\n")
            sys.exit(3)
    sys.stderr.write(f"scenario: timed out after {timeout_s:.0f} s waiting for {what}\n")
    sys.exit(3)


def await_ack(args):
    ack = poll(args.events, lambda ev: next((e for e in ev if e.get("event") == "ack" and
                                             e.get("command_id") == args.id and e.get("state") in FINAL), None),
               args.timeout_s, f"the end of {args.id}")
    if ack["state"] != "COMPLETED":
        sys.stderr.write(f"scenario: {args.id} {ack['state']}: {ack.get('reason', '')}\n")
        sys.exit(1)


def await_alarm(args):
    alarm = poll(args.events, lambda ev: next((e for e in ev if e.get("event") == "alarm" and not e["predicted"]
                                               and e["severity"] == "CRITICAL" and e["state"] == "RAISED"
                                               and e["maneuver_id"] == args.maneuver),
                                              None),
                 args.timeout_s, f"an actual SSV alarm of {args.maneuver}")
    print(alarm["alarm_id"])


def summary(args):
    ev = events(args.events)
    attitude = [e for e in ev if e.get("event") == "attitude"]
    plans = {e["plan_id"]: e for e in ev if e.get("event") == "plan"}
    ok = True
    print("Maneuvers (propellant from the actuator's thruster on-times, against the planner's prediction):")
    total = 0.0
    for mid in args.ids:
        plan = plans.get(mid)
        done = next((e for e in ev if e.get("event") == "ack" and e["command_id"] == mid and e["state"] in FINAL), None)
        if plan is None or done is None:
            print(f"  {mid}: no plan or no end seen")
            ok = False
            continue
        start, end = plan["start_t_s"], plan["start_t_s"] + plan["duration_s"]
        before = next((a for a in reversed(attitude) if a["t_s"] <= start), None)
        after = next((a for a in attitude if a["t_s"] >= end), None)
        line = (f"  {mid}: {plan['algorithm']} {plan['from']} -> {plan['to']}, {plan['duration_s'] / 60:.0f} min "
                f"from t={start:.0f} s: {done['state']}")
        if before and after:
            used = after["propellant_kg"] - before["propellant_kg"]
            total += used
            line += (f"; propellant {used:.2f} kg (predicted {plan['predicted_propellant_kg']:.2f} kg); "
                     f"final attitude error {after['attitude_error_deg']:.2f} deg")
        print(line)
        ok = ok and done["state"] == "COMPLETED"
    if attitude:
        print(f"  propellant: {total:.2f} kg in these maneuvers; {attitude[-1]['propellant_kg']:.2f} kg in all "
              f"(holds included) by t={attitude[-1]['t_s']:.0f} s")
    alarms = {}
    for e in ev:
        if e.get("event") == "alarm":
            alarms.setdefault(e["alarm_id"], []).append(e)
    print("SSV alarms (predicted = from screening the plan before it flew; actual = from the live monitor; "
          "WARNING = the early band, CRITICAL = an SSV):")
    counts = {"RAISED": 0, "CLEARED": 0, "ACKNOWLEDGED": 0}
    for aid, history in alarms.items():
        last = history[-1]
        seen = []
        for e in history:
            if e["state"] not in seen:
                seen.append(e["state"])
        for s in seen:
            counts[s] = counts.get(s, 0) + 1
        times = []
        if last["raised_t_s"] >= 0:
            times.append(f"raised t={last['raised_t_s']:.0f} s")
        if last["cleared_t_s"] >= 0:
            times.append(f"cleared t={last['cleared_t_s']:.0f} s ({last['clear_reason']})")
        if last["acknowledged_t_s"] >= 0:
            times.append(f"acknowledged t={last['acknowledged_t_s']:.0f} s")
        unit = "deg/min" if last["kind"] == "rate" else "min"
        print(f"  {'predicted' if last['predicted'] else 'ACTUAL   '} {last['severity']:8s} {last['kind']:5s} {aid}: "
              f"{' -> '.join(seen)}, worst {last['value']:.2f} {unit} ({', '.join(times)})")
    if not alarms:
        print("  none")
    print(f"  {counts['RAISED']} raised, {counts['CLEARED']} cleared, {counts['ACKNOWLEDGED']} acknowledged; "
          f"{sum(1 for h in alarms.values() if not h[-1]['predicted'] and h[-1]['severity'] == 'CRITICAL')} actual "
          f"CRITICAL")
    unacked = [aid for aid, h in alarms.items() if h[-1]["state"] != "ACKNOWLEDGED"]
    if unacked:
        print(f"  not acknowledged: {', '.join(unacked)}")
    sys.exit(0 if ok else 1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    a = sub.add_parser("await-ack")
    a.add_argument("events")
    a.add_argument("id")
    a.add_argument("--timeout-s", type=float, default=600)
    a.set_defaults(func=await_ack)
    a = sub.add_parser("await-alarm")
    a.add_argument("events")
    a.add_argument("maneuver")
    a.add_argument("--timeout-s", type=float, default=600)
    a.set_defaults(func=await_alarm)
    a = sub.add_parser("summary")
    a.add_argument("events")
    a.add_argument("ids", nargs="+")
    a.set_defaults(func=summary)
    args = ap.parse_args()
    args.func(args)


if __name__ == "__main__":
    main()
