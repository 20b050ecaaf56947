#!/usr/bin/env bash
# Installs the Debian packages sphase needs; does nothing when they are all present.
set -euo pipefail
pkgs=(g++ cmake make libtomlplusplus-dev libcli11-dev libeigen3-dev libhdf5-dev
      libgtest-dev libbenchmark-dev libhypre-dev python3-matplotlib python3-vtk9 python3-numpy)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then exit 0; fi
echo "sphase: installing ${missing[*]}"
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
