#!/usr/bin/env bash
# Installs missing Debian packages, then configures and builds iss-gnc (Release, warnings as errors) in build/.
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default
