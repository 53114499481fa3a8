#!/usr/bin/env bash
# Sets up deltasph on Debian 12 and runs it:
#   ./setup.sh run [deltasph run options]   install what is missing, build, run the default case
#   ./setup.sh test                          install what is missing, build, run the whole test suite
#   ./setup.sh build                         install what is missing and build only
# Installing packages needs root (apt-get); building and running do not.
set -euo pipefail
cd "$(dirname "$0")"

packages=(cmake g++ make pkg-config libeigen3-dev catch2 libtomlplusplus-dev nlohmann-json3-dev
          libcgal-dev libhdf5-dev hdf5-tools libosmesa6-dev libvtk9-dev fonts-dejavu-core
          openmpi-bin libopenmpi-dev python3-meshio)

install_packages() {
  local missing=()
  for p in "${packages[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    echo "setup.sh: missing Debian packages: ${missing[*]}; run as root to install them" >&2
    exit 1
  fi
  echo "setup.sh: installing ${missing[*]}" >&2
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
}

jobs=$(nproc 2>/dev/null || echo 2)

build() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
  cmake --build build -j "$jobs"
}

# The unit tests of the core again, under AddressSanitizer and UBSan.
sanitized_tests() {
  cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDELTASPH_SANITIZE=ON \
        -DDELTASPH_CORE_ONLY=ON >/dev/null
  cmake --build build-sanitize -j "$jobs"
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    ctest --test-dir build-sanitize --output-on-failure -j "$jobs"
}

command=${1:-run}
[ $# -gt 0 ] && shift
case "$command" in
  build)
    install_packages; build ;;
  run)
    install_packages; build
    ./build/app/deltasph run --out out/default "$@" ;;
  test)
    install_packages; build
    ctest --test-dir build --output-on-failure -j "$jobs"
    sanitized_tests ;;
  *)
    echo "usage: ./setup.sh run|test|build" >&2; exit 1 ;;
esac
