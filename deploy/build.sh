#!/usr/bin/env bash
# Installs missing Debian packages, configures and builds iss-gnc (Release, warnings as errors) in build/, and makes
# (or keeps, when still good) the DDS-Security PKI every participant authenticates with (deploy/security/make-pki.sh:
# $GNC_PKI_DIR, else ~/.local/state/iss-gnc/pki, outside the repository).
set -euo pipefail
cd "$(dirname "$0")/.."
./deploy/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default
./deploy/security/make-pki.sh
