#!/usr/bin/env bash
# Installs the Debian packages the project needs (only the missing ones) and builds it in
# Release into build/. Idempotent: a second run installs nothing and rebuilds only what changed.
#   deploy/setup.sh [--quiet]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
quiet=0
[[ "${1:-}" == "--quiet" ]] && quiet=1
log() { [[ $quiet == 1 ]] || echo "setup: $*" >&2; }

packages=(
  build-essential cmake ninja-build pkg-config python3
  libeigen3-dev nlohmann-json3-dev libcli11-dev libgtest-dev
  libfastrtps-dev fastddsgen cyclonedds-dev cyclonedds-tools
  libgmsh-dev gmsh libzstd-dev zlib1g-dev
  libmetis-dev libopenmpi-dev openmpi-bin
  python3-vtk9 python3-matplotlib
  openssl
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  log "installing ${missing[*]}"
  if [[ $(id -u) -ne 0 ]]; then sudo=sudo; else sudo=; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# The JavaScript MCAP readers that check recordings independently (tests/recorder/js).
js="$here/tests/recorder/js"
if [[ -f "$js/package-lock.json" ]] && command -v npm >/dev/null; then
  if [[ ! -d "$js/node_modules" || "$js/package-lock.json" -nt "$js/node_modules" ]]; then
    log "installing the JavaScript MCAP readers (npm ci)"
    (cd "$js" && npm ci --silent --no-audit --no-fund >/dev/null && touch node_modules)
  fi
fi

build="${FLIGHT_BUILD_DIR:-$here/build}"
if [[ ! -f "$build/build.ninja" ]]; then
  log "configuring $build"
  # /usr/bin/python3 is Debian's, which has the python3-* packages the tests use.
  cmake -S "$here" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DPython3_EXECUTABLE=/usr/bin/python3 >/dev/null
fi
log "building (Release) in $build"
jobs="${FLIGHT_BUILD_JOBS:-$(nproc)}"
set +e
if [[ $quiet == 1 ]]; then
  out=$(cmake --build "$build" -j "$jobs" 2>&1); status=$?
  [[ $status -eq 0 ]] || echo "$out" >&2
else
  cmake --build "$build" -j "$jobs" 2>&1 | grep -vE '^\[[0-9]+/[0-9]+\] '
  status=${PIPESTATUS[0]}
fi
set -e
if [[ $status -ne 0 ]]; then echo "setup: the build failed" >&2; exit "$status"; fi
log "ready: $build"
