#!/usr/bin/env bash
# Installs the Debian packages Trestle needs (only those missing), then configures and builds
# a Release build in build/. Quiet and quick when everything is already in place.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(cmake g++ make libeigen3-dev libsuitesparse-dev libspectra-dev libpugixml-dev
          libvtk9-dev libcli11-dev catch2 python3-matplotlib)
packages+=(mount util-linux)  # tests/check_full_disk.sh mounts a tmpfs in a mount namespace of its own
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

build_dir=${TRESTLE_BUILD_DIR:-build}
if [ ! -f "$build_dir/CMakeCache.txt" ]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
# Two cores on the reference machine: more jobs only starve each other.
log="$build_dir/build.log"
if ! cmake --build "$build_dir" -j"${TRESTLE_JOBS:-2}" >"$log" 2>&1; then
  grep -E -A3 "error" "$log" | head -60 >&2 || true
  echo "setup: build failed; the full log is $log" >&2
  exit 1
fi
grep -E "warning:" "$log" >&2 || true
