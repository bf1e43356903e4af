# shellcheck shell=bash
# Shared by scripts/demo, scripts/test and scripts/fuzz: install the missing Debian packages, configure once, build.
# Sourced, not run; the caller sets -euo pipefail.

HUYGENS_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

# Every Debian 12 package the build and the tests need (cmake/HuygensDependencies.cmake finds them).
HUYGENS_PACKAGES=(
  build-essential cmake pkg-config ccache
  libeigen3-dev libceres-dev libnlopt-cxx-dev
  libompl-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  coinor-libipopt-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev
  libgtest-dev googletest libbenchmark-dev
  libplplot-dev plplot-driver-cairo
  cyclonedds-dev cyclonedds-tools
  clang libclang-rt-dev python3
  libfastcdr-dev libsqlite3-dev libzstd-dev liblz4-dev zlib1g-dev
  pybind11-dev python3-dev python3-numpy python3-pytest python3-matplotlib
)

# Installs only the packages that are not installed yet (nothing, and no apt-get, on a second run).
huygens_install_packages() {
  if ! command -v dpkg-query >/dev/null 2>&1; then
    echo "huygens: not a Debian system; install the equivalents of: ${HUYGENS_PACKAGES[*]}" >&2
    return 0
  fi
  local missing=() package
  for package in "${HUYGENS_PACKAGES[@]}"; do
    if [[ "$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null || true)" != "install ok installed" ]]; then
      missing+=("$package")
    fi
  done
  if ((${#missing[@]} == 0)); then
    return 0
  fi
  local sudo=()
  if [[ "$(id -u)" -ne 0 ]]; then
    sudo=(sudo)
  fi
  echo "huygens: installing ${missing[*]}"
  "${sudo[@]}" apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
}

# huygens_build DIR [CMAKE_ARGS...] [-- BUILD_ARGS...]: configures DIR once (kept and reused afterwards), then builds
# it (BUILD_ARGS, e.g. --target NAME..., go to cmake --build).
huygens_build() {
  local dir="$1" configure=() build=()
  shift
  while (($#)) && [[ "$1" != -- ]]; do
    configure+=("$1")
    shift
  done
  if (($#)); then
    shift
    build=("$@")
  fi
  if [[ ! -f "$dir/CMakeCache.txt" ]]; then
    # Debian's interpreter (with python3-numpy and pybind11), not another python3 that PATH may name first
    cmake -S "$HUYGENS_ROOT" -B "$dir" -DPython3_EXECUTABLE=/usr/bin/python3 "${configure[@]}"
  fi
  cmake --build "$dir" -j"$(nproc)" "${build[@]}"
}
