#!/usr/bin/env bash
# `make run`: the default launch scenario over DDS on loopback (see rescue-sim launch --help).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-42}"
exec rescue-sim launch "$here/src/rescue_sim/config/default.yaml" "$@"
