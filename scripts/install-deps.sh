#!/usr/bin/env bash
# Installs the Debian packages the project needs, only those missing.
set -euo pipefail
packages=(g++ clang libclang-rt-dev cmake make ccache python3 libcgal-dev libcgal-demo libboost-dev libgmp-dev libmpfr-dev
          libeigen3-dev libtbb-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev librsvg2-bin libceres-dev
          python3-numpy python3-dev python3-pytest pybind11-dev doxygen)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -ne 0 ] && SUDO=sudo
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
