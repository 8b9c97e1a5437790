#!/usr/bin/env bash
# Sets the project up (packages + Release build) and runs every test suite with CTest:
# the GoogleTest suites of each service's library and the flight tests that start the
# services as processes (tests/flight). Long validations are not here: see the README.
#   deploy/test.sh [extra ctest arguments, e.g. -R Bus]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/deploy/setup.sh"
build="${FLIGHT_BUILD_DIR:-$here/build}"
cd "$build"
ctest --output-on-failure --timeout 600 -j "${FLIGHT_TEST_JOBS:-2}" "$@"
