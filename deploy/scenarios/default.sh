#!/bin/sh
# The default scenario of the service graph (the README's first command, deploy/run.sh, runs it this way):
#
#   deploy/gnc-launch --run-after deploy/scenarios/default.sh
#
# The launcher starts the default graph (deploy/graph/default.json: lockstep time, beta = 0, the ISS holding +XVV
# from t = 0, which is an orbit noon), then runs this script with GNC_DOMAIN, GNC_BIN_DIR and GNC_LOG_DIR set, and
# stops the graph when it ends. What it does, as an operator would from gnc-ground:
#   1. +XVV held at orbit noon;
#   2. eigenaxis +XVV -> -XVV in 93 min, starting now (t ~ 0, just after noon), in lockstep time;
#   3. at the next orbit noon, a frozen-sun pitch from -XVV that raises an actual SSV alarm;
#   4. the alarms acknowledged;
#   5. a closing summary: propellant per maneuver and in total, alarms raised / cleared / acknowledged, and where
#      the flight recording is (with the commands that re-screen the frozen-sun pitch from it).
# The operator console's address (gnc-console, docs/console.md) is printed first: the whole run can be watched there.
# A live monitor (`gnc-ground watch`) runs in the background throughout: acks, plans, alarms, service
# liveliness, and attitude and thermal-status lines every 5 sim minutes. Exit code 0 when both maneuvers
# completed and an actual alarm was raised and acknowledged.
set -eu

: "${GNC_DOMAIN:?run me with deploy/gnc-launch --run-after}"
BIN=${GNC_BIN_DIR:-$(dirname "$0")/../../build/bin}
LOGS=${GNC_LOG_DIR:-${TMPDIR:-/tmp}}
HERE=$(cd "$(dirname "$0")" && pwd)
EVENTS=$LOGS/scenario-events.jsonl        # every event as JSON, for the waits and the summary
RUN=$(date +%H%M%S)                       # command ids are unique per run (duplicates are ignored)
M1=eigenaxis-$RUN
M2=frozen-sun-$RUN

ground() { "$BIN/gnc-ground" --domain "$GNC_DOMAIN" ${GNC_INSECURE:+--insecure} "$@"; }
events() { python3 "$HERE/scenario_events.py" "$@"; }
step() { printf '\n==== %s\n' "$*"; }
note() { printf '     %s\n' "$*"; }

# send ID ARGS...: one gnc-ground command with a fixed id (its acks show in the monitor). gnc-ground writes as
# soon as the first ground/command reader has matched, so a command can be lost before the service it is for
# has matched: with no answer in 8 s (exit 3) it is sent again with the same id, up to 3 times -- services ignore
# duplicate ids, so nothing can run twice.
send() {
    id=$1
    shift
    for attempt in 1 2 3; do
        rc=0
        ground --timeout-s 8 "$@" --id "$id" >/dev/null 2>"$LOGS/send.err" || rc=$?
        [ "$rc" -eq 3 ] || break
        note "no answer to $id (attempt $attempt)"
    done
    [ "$rc" -eq 0 ] || cat "$LOGS/send.err" >&2
    return "$rc"
}

WATCHES=
stop_watches() {
    # SIGTERM: a non-interactive sh starts background jobs with SIGINT ignored
    for pid in $WATCHES; do kill -TERM "$pid" 2>/dev/null || true; done
    for pid in $WATCHES; do wait "$pid" 2>/dev/null || true; done
    WATCHES=
}
trap stop_watches EXIT

step "iss-gnc default scenario on DDS domain $GNC_DOMAIN (lockstep time, beta = 0)"
note "live monitor below: [t= sim s] ACK / PLAN / ALARM / ATT / THERM lines; [wall] service liveliness"
# The operator console (docs/console.md) writes its address, with the per-run operator token, into the state dir.
if [ -n "${GNC_STATE_DIR:-}" ]; then
    n=0
    until [ -s "$GNC_STATE_DIR/console.url" ] || [ "$n" -ge 50 ]; do n=$((n + 1)); sleep 0.1; done
    if [ -s "$GNC_STATE_DIR/console.url" ]; then
        note "operator console (open it in a browser on this machine): $(cat "$GNC_STATE_DIR/console.url")"
    else
        note "operator console: not up (see its log, console.log in $LOGS)"
    fi
fi
"$BIN/gnc-ground" --domain "$GNC_DOMAIN" ${GNC_INSECURE:+--insecure} watch --every-s 300 &
WATCHES="$WATCHES $!"
"$BIN/gnc-ground" --domain "$GNC_DOMAIN" ${GNC_INSECURE:+--insecure} --json watch --every-s 10 >"$EVENTS" 2>/dev/null &
WATCHES="$WATCHES $!"
n=0
until grep -q '"event":"attitude"' "$EVENTS" 2>/dev/null; do
    n=$((n + 1))
    [ "$n" -le 100 ] || { echo "scenario: no attitude/state from the graph after 20 s" >&2; exit 1; }
    sleep 0.2
done

step "1/5  +XVV held at orbit noon (t = 0 is a noon at beta = 0: the sun is straight overhead, on body -Z)"
send "hold-$RUN" hold --attitude +XVV --wait

step "2/5  eigenaxis +XVV -> -XVV in 93 min, start now (a 180-deg yaw about the nadir axis)"
send "$M1" maneuver --from +XVV --to -XVV --algorithm eigenaxis --duration-min 93 --start now
events await-ack "$EVENTS" "$M1"
# The planner holds the target after a maneuver under the maneuver's id, and the monitor accumulates cone dwell
# from the start of the maneuver: over the 93 min plus the orbit until the next noon, the sun circling the body
# at -XVV would fill a 20-min dwell in one cone. A fresh hold restarts the count, as an operator would do.
note "$M1 completed; commanding a fresh -XVV hold until the next maneuver"
send "hold2-$RUN" hold --attitude -XVV --wait

# The frozen sun. In any LVLH hold the sun turns about the orbit normal at n = 3.87 deg/min (93-min orbit) as
# seen from the body, which passes the SSV rate test (1.67 deg/min). The LVLH frame itself rotates about the
# orbit normal; at -XVV (yaw 180) body +Y points along the orbit normal, so the body turns at +n about +Y. A
# pitch at rate q about body Y (relative to LVLH) makes that n + q: pitching *down* (ypr:180,-160,0: 160 deg in
# 40 min, 4.4 deg/min while coasting) leaves |n + q| = 0.6 deg/min -- the sun stands still in the body, i.e.
# a frozen sun and an SSV alarm. (Pitching up, ypr:180,160,0, would spin the sun at 8.3 deg/min: no alarm.
# From +XVV, body +Y points the other way, which is why ypr:0,160,0 freezes the sun there.) Starting at orbit
# noon puts the slow-sun part in the 56.8-min sunlit arc; the eigenaxis peak rate, 4.4 deg/min = 0.07 deg/s, is
# well inside the planner's 0.2 deg/s limit.
step "3/5  frozen-sun pitch -XVV -> ypr:180,-160,0 in 40 min from the next orbit noon"
# Its screening predicts the SSV, so the planner would refuse it: --accept-ssv says the operator means it.
send "$M2" maneuver --from -XVV --to ypr:180,-160,0 --algorithm eigenaxis --duration-min 40 --start orbit-noon --accept-ssv
note "waiting for orbit noon, then for the live monitor's first actual SSV alarm"
alarm=$(events await-alarm "$EVENTS" "$M2")
note "actual SSV alarm $alarm raised"

step "4/5  acknowledge the alarms (predicted ones from the plan's screening, and the actual one)"
send "ack-$RUN-1" ack --all
events await-ack "$EVENTS" "$M2"
note "$M2 completed"
send "ack-$RUN-2" ack --all     # whatever was raised after the first acknowledgement
sleep 1

stop_watches
step "5/5  summary"
events summary "$EVENTS" "$M1" "$M2"
if [ -n "${GNC_STATE_DIR:-}" ] && [ -f "$GNC_STATE_DIR/recording.db3" ]; then
    note "flight recording (every sample of every topic, docs/recording.md): $GNC_STATE_DIR/recording.db3"
    note "  re-screen the frozen-sun pitch offline:"
    note "  $BIN/gnc-analyze export --recording $GNC_STATE_DIR/recording.db3 --maneuver $M2 --out $M2.csv"
    note "  $BIN/gnc-analyze ssv --trajectory $M2.csv"
fi
python3 - "$EVENTS" "$M2" <<'EOF'
import json, sys
path, m2 = sys.argv[1:]
alarms = {}
for line in open(path):
    try:
        e = json.loads(line)
    except ValueError:
        continue
    if e.get("event") == "alarm":
        alarms[e["alarm_id"]] = e
actual = [a for a in alarms.values() if not a["predicted"] and a["severity"] == "CRITICAL" and a["maneuver_id"] == m2]
if not actual:
    sys.exit("scenario: the frozen-sun pitch raised no actual SSV alarm")
if any(a["state"] != "ACKNOWLEDGED" for a in alarms.values()):
    sys.exit("scenario: some alarms are not acknowledged")
EOF
