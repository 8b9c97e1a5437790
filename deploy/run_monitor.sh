#!/usr/bin/env bash
# Starts the flight monitor alone: it writes history.csv and summary.json into --out.
#   deploy/run_monitor.sh [--dds fastdds|cyclone] [--domain ID] [--scenario FILE] [--out DIR]
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
[[ "${FLIGHT_NO_SETUP:-0}" == 1 ]] || "$here/deploy/setup.sh" --quiet
exec "${FLIGHT_BUILD_DIR:-$here/build}/services/recorder/flight_monitor" "$@"
