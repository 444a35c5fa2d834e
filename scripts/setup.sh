#!/usr/bin/env bash
# Installs the Debian packages rotviz builds and tests on, if any is missing. Runs apt-get as root,
# or through sudo when not root.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  libeigen3-dev libcli11-dev nlohmann-json3-dev
  libosmesa6-dev libassimp-dev libstb-dev libdeflate-dev zlib1g-dev
  libgtest-dev libbenchmark-dev
  python3-jsonschema valgrind
)

# --list: print the packages, one a line, and install nothing (scripts/check-deps.sh reads them).
if [ "${1:-}" = "--list" ]; then
  printf '%s\n' "${packages[@]}"
  exit 0
fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  exit 0
fi

echo "rotviz setup: installing ${missing[*]}" >&2
sudo=()
if [ "$(id -u)" -ne 0 ]; then
  sudo=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo[@]}" apt-get update -qq
"${sudo[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
