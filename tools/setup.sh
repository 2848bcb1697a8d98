#!/usr/bin/env bash
# Installs every Debian 12 package that the build, the tests and the benchmarks need.
# Run as root on a fresh machine. Idempotent: when everything is there it prints nothing.
set -euo pipefail

packages=(
  cmake make g++ binutils pkg-config       # toolchain (nm for the no-heap check)
  googletest libgtest-dev libgmock-dev     # tests
  libbenchmark-dev valgrind                # benchmarks, instruction counts
  libeigen3-dev libnlopt-cxx-dev           # host_sim numerics and tuning
  libcli11-dev nlohmann-json3-dev libfmt-dev  # host_sim command line, JSON, formatting
  libopenmpi-dev openmpi-bin               # campaigns across MPI ranks (CPT_WITH_MPI)
  g++-aarch64-linux-gnu qemu-user          # the aarch64 cross build, its tests run under qemu
  clang libclang-rt-14-dev                 # the fuzz preset: clang's libFuzzer and sanitizers
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "setup.sh: missing packages (${missing[*]}); run as root to install them" >&2
  exit 1
fi
echo "setup.sh: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
# A fresh machine's first boot often runs apt-daily or unattended-upgrades, which hold the
# package lock for a while: wait for it (up to 10 minutes) instead of failing at once.
apt_wait=(-o DPkg::Lock::Timeout=600)
apt-get "${apt_wait[@]}" update -qq
apt-get "${apt_wait[@]}" install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
