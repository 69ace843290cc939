#!/usr/bin/env bash
# Install the Debian 12 (bookworm) packages isolayout needs to build and run.
#
# Only packages that are not installed yet are installed, so on a warm machine
# this is a quick no-op (no apt-get update, no network).  Works as root (a fresh
# chroot or container has no sudo) or as a normal user with sudo.
#
# Usage: scripts/install-deps.sh [--ci] [--check]
#   --ci      also the tools of CI's fault steps (.ci/run): clang with libFuzzer
#             (clang, libclang-rt-14-dev) for tests/fuzz, gcovr for coverage
#   --check   only report missing packages; exit 1 if any are missing.
#
# Environment:
#   ISOLAYOUT_EXTRA_PKGS   extra Debian packages to install (space separated)
set -euo pipefail

# Build + run dependencies.  Keep this list in sync with the README.
#   build-essential        gcc, make, libc6-dev
#   cmake, pkg-config      build system; pkg-config modules used:
#                          lapacke, yaml-0.1, nlopt, plplot (+ ompi-c / MPI via CMake)
#   liblapacke-dev, liblapack-dev, libblas-dev   LAPACKE and the reference
#                          LAPACK / BLAS it runs on (CMakeLists.txt points the
#                          programs at them, whatever else is installed), so
#                          committed results reproduce bit for bit
#   libnlopt-dev           optimiser
#   libyaml-dev            YAML problem files (libyaml, pkg-config yaml-0.1)
#   libplplot-dev          plotting; plplot-driver-cairo gives the pngcairo /
#                          svgcairo / pdfcairo devices (the plain "svg" device is
#                          in libplplot17 itself)
#   libopenmpi-dev, openmpi-bin   optional MPI build (-DISOLAYOUT_MPI=ON)
#   libjs-three            three.js (and its OrbitControls), inlined into
#                          report.html's 3D view at build time
#   chromium               the tests open report.html in headless chromium
#                          (tests/html_check.sh; skipped when it is absent)
PKGS=(
  build-essential
  cmake
  pkg-config
  liblapacke-dev
  liblapack-dev
  libblas-dev
  libnlopt-dev
  libyaml-dev
  libplplot-dev
  plplot-driver-cairo
  libopenmpi-dev
  openmpi-bin
  libjs-three
  chromium
)
# Only with --ci (the Quick start does not need them).
CI_PKGS=(
  clang
  libclang-rt-14-dev
  gcovr
)
if [[ -n "${ISOLAYOUT_EXTRA_PKGS:-}" ]]; then
  # shellcheck disable=SC2206  # word splitting intended
  PKGS+=(${ISOLAYOUT_EXTRA_PKGS})
fi

check_only=0
for arg in "$@"; do
  case "$arg" in
    --check) check_only=1 ;;
    --ci) PKGS+=("${CI_PKGS[@]}") ;;
    -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
    *) echo "install-deps.sh: unknown argument: $arg" >&2; exit 2 ;;
  esac
done

if ! command -v dpkg-query >/dev/null 2>&1 || ! command -v apt-get >/dev/null 2>&1; then
  echo "install-deps.sh: this script needs a Debian/Ubuntu system (dpkg + apt-get)." >&2
  exit 1
fi

missing=()
for p in "${PKGS[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [[ "$status" == installed ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#PKGS[@]} required Debian packages are installed."
  exit 0
fi

echo "install-deps: missing packages: ${missing[*]}"
if [[ $check_only -eq 1 ]]; then
  exit 1
fi

SUDO=()
if [[ $(id -u) -ne 0 ]]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO=(sudo)
  else
    echo "install-deps.sh: not root and sudo is not available; run as root:" >&2
    echo "  apt-get update && apt-get install -y --no-install-recommends ${missing[*]}" >&2
    exit 1
  fi
fi

APT_OPTS=(-q -o Acquire::Retries=3 -o DPkg::Lock::Timeout=600 -o Dpkg::Use-Pty=0)
start=$(date +%s)
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get "${APT_OPTS[@]}" update
"${SUDO[@]}" env DEBIAN_FRONTEND=noninteractive apt-get "${APT_OPTS[@]}" install -y --no-install-recommends "${missing[@]}"

# Verify: every package must now be installed.
still=()
for p in "${missing[@]}"; do
  status=$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)
  [[ "$status" == installed ]] || still+=("$p")
done
if [[ ${#still[@]} -ne 0 ]]; then
  echo "install-deps.sh: still not installed after apt-get: ${still[*]}" >&2
  exit 1
fi
echo "install-deps: installed ${#missing[@]} package(s) in $(( $(date +%s) - start ))s."
