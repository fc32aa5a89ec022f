#!/usr/bin/env bash
# The main job: set up, build, then run the service graph with its default scenario (deploy/scenarios/default.sh):
# +XVV held at orbit noon, the eigenaxis +XVV -> -XVV in 93 min in lockstep time with the live monitor on screen,
# then a frozen-sun pitch that raises an SSV alarm, the alarms acknowledged, and a closing summary.
# The launcher stops every service afterwards (also on Ctrl-C) and leaves nothing in /dev/shm.
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/build.sh
# The services run at real-time priority (SCHED_FIFO 10) as onboard GN&C tasks do, where the system permits it
# (GNC_RT_PRIORITY=0: normal priority): on a shared 2-core machine it doubles the lockstep rate (README, Benchmarks).
exec ./deploy/gnc-launch --domain "${GNC_DOMAIN:-7}" --bin-dir build/bin --rt-priority "${GNC_RT_PRIORITY:-10}" \
    --run-after deploy/scenarios/default.sh
