#!/usr/bin/env bash
# Installs the Debian packages linefocus needs (only those missing), then configures and builds
# it in build/. Run as root on Debian 12 or later.
#
# usage: scripts/setup.sh
set -euo pipefail
# --help: the comment at the top of this file, without its '#'.
if [[ ${1:-} == -h || ${1:-} == --help ]]; then
  awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"
  exit 0
fi
cd "$(dirname "$0")/.."

packages=(build-essential cmake pkg-config libeigen3-dev libyaml-cpp-dev libcli11-dev
  nlohmann-json3-dev libspng-dev
  libopencv-core-dev libopencv-imgproc-dev libopencv-imgcodecs-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libaravis-dev libusb-1.0-0-dev zlib1g-dev
  python3 python3-numpy python3-matplotlib python3-spectral python3-pywt)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The Aravis backend explicitly: its default is decided once, when build/ is first configured, and
# a build/ configured before libaravis-dev was installed would keep it off.
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DLF_WITH_ARAVIS=ON >/dev/null
cmake --build build -j "$(nproc)"
