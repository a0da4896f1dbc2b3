#!/usr/bin/env bash
# Run every test: core unit tests, node tests and the system tests over DDS (loopback).
# Expects `source ros2_ws/activate` (the Makefile does it). Extra arguments go to pytest.
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
cd "$here"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-42}"
export MPLBACKEND=Agg
python -m pytest -c "$here/pytest.ini" src/rescue_sim/test tests "$@"
