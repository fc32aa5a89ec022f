#!/usr/bin/env bash
# The main job: set up, build, then run the default analysis — the solar beta angle over the coming year
# (seed 000 Fig. 2) and the SSV screening of an LVLH hold over the whole beta range.
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/build.sh
analyze=build/bin/gnc-analyze
echo
"$analyze" beta-year --days 365
echo
"$analyze" screen-hold --attitude +XVV --beta-min -75 --beta-max 75 --step 5
