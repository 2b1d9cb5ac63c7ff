#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and tests with, and only
# those that are missing. Idempotent: a second run installs nothing and says so.
# Needs root (or sudo) only when something is actually missing.
set -euo pipefail

packages=(
  # host build
  cmake ninja-build g++ make ccache
  libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libtinyxml2-dev libyaml-cpp-dev nlohmann-json3-dev
  # simulator and test oracles (never linked into firmware)
  libode-dev libmujoco-dev liborocos-kdl-dev
  # tuning tool
  libpagmo-dev libopenmpi-dev openmpi-bin
  # CAN tooling used by tests to read our captures
  can-utils tshark
  # cross targets and their emulators
  g++-aarch64-linux-gnu qemu-user
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm
  # fuzzing and sanitizer runtimes
  clang libclang-rt-14-dev
)

missing=()
for p in "${packages[@]}"; do
  # dpkg-query prints "install ok installed" only for a fully configured package.
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present, nothing to install"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing package(s): ${missing[*]}"
sudo=""
if [[ $(id -u) -ne 0 ]]; then
  command -v sudo >/dev/null || { echo "install-deps: not root and no sudo; install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
# tshark asks whether non-root users may capture; answer once, non-interactively.
echo "wireshark-common wireshark-common/install-setuid boolean false" | $sudo debconf-set-selections
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
