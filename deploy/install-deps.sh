#!/usr/bin/env bash
# Installs, only when missing, every Debian 12 package iss-gnc needs to build, test and run.
# Idempotent: prints nothing and touches nothing when all packages are present.
set -euo pipefail

packages=(
  # toolchain
  cmake g++ make pkg-config ninja-build git
  # middleware: Fast DDS 2.9, its CDR library, the IDL code generator (pulls a JRE) and the CLI
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  # network namespaces, links and link loss of the multi-host tests (ip, tc, nft)
  iproute2 nftables
  # math, optimal control, CLI, JSON
  libeigen3-dev coinor-libipopt-dev coinor-libclp-dev libcli11-dev nlohmann-json3-dev
  # Ipopt's pkg-config links -llapack -lblas: their .so links live in the -dev packages
  liblapack-dev libblas-dev
  # CRC-32 of checkpoint slots (zlib's table-sliced implementation)
  zlib1g-dev
  # flight recordings (docs/recording.md): SQLite, and its shell for looking into one
  libsqlite3-dev sqlite3
  # batch analyses over MPI ranks (gnc-analyze --mpi, docs/deployment.md): Open MPI's library and mpirun
  libopenmpi-dev openmpi-bin
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # readiness and the watchdog of the installed systemd units (sd_notify)
  libsystemd-dev
  # the operator console (docs/console.md): HTTP server library and the page's chart library; its browser test
  # drives headless Chromium through Selenium
  libcpp-httplib-dev libjs-chart.js chromium chromium-driver python3-selenium
  # tools used by the launcher, tests and docs generation
  python3 procps psmisc gnuplot-nox openssl
  # the stacks of a failed graph test's spinning threads (tests/integration/support/process_probe.py)
  gdb
  # a foreign DDS implementation for security.outsiders (Cyclone DDS's ddsperf, no credentials)
  cyclonedds-tools
  # the Debian package (cpack -G DEB, docs/deployment.md): dpkg-shlibdeps finds its library dependencies and file
  # tells it which installed files are programs; systemd-analyze verifies its units in the package tests
  dpkg-dev file systemd
)

# A debootstrapped root has no /etc/hosts, so "localhost" does not resolve there -- and chromedriver reaches the
# browser it starts at localhost (console.browser_frozen_sun: "session not created"). An installed Debian has the
# two standard lines; add them only where the name does not resolve at all.
if ! getent hosts localhost >/dev/null 2>&1 && [[ "$(id -u)" == 0 ]]; then
  printf '127.0.0.1\tlocalhost\n::1\t\tlocalhost ip6-localhost ip6-loopback\n' >> /etc/hosts
  echo "install-deps.sh: localhost did not resolve; added it to /etc/hosts" >&2
fi

missing=()
for pkg in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$pkg")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

if [[ "$(id -u)" != 0 ]]; then
  echo "install-deps.sh: missing Debian packages: ${missing[*]}" >&2
  echo "install-deps.sh: run as root (e.g. sudo $0) to install them" >&2
  exit 1
fi

echo "install-deps.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq >/dev/null
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
echo "install-deps.sh: done" >&2
