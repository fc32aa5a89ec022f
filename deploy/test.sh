#!/usr/bin/env bash
# Set up, build, and run the whole test suite (unit + integration) through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/build.sh
ctest --preset default
