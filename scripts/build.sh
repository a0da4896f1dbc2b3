#!/usr/bin/env bash
# Build the colcon workspace ros2_ws/ from src/ (rescue_msgs, rescue_sim and, only where the
# environment has no tf2_msgs, the stand-in src/compat/tf2_msgs).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
# shellcheck disable=SC1091
source "$here/.venv/bin/activate"
export AMENT_PREFIX_PATH="$VIRTUAL_ENV${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
ignore=()
if python - <<'PY'
import os, sys
own = os.path.join(os.environ.get('WS', ''), 'install')
for prefix in os.environ['AMENT_PREFIX_PATH'].split(os.pathsep):
    if prefix and not prefix.startswith(own) and os.path.exists(
            os.path.join(prefix, 'share', 'ament_index', 'resource_index', 'packages', 'tf2_msgs')):
        sys.exit(0)
sys.exit(1)
PY
then
  ignore=(--packages-ignore tf2_msgs)
  echo "build: using the environment's tf2_msgs"
fi
cd "$here/ros2_ws"
WS="$here/ros2_ws" colcon --log-base log build --base-paths ../src "${ignore[@]}" \
  --event-handlers console_cohesion- summary+ desktop_notification- status- terminal_title- "$@"
# Write the install tree's bytecode (where PYTHONDONTWRITEBYTECODE is set, as on this
# machine, Python would compile every module from source at each start: 0.08 s of each run).
python -m compileall -q -j 2 "$here"/ros2_ws/install/*/lib/python3*/site-packages
# Compile the numba kernels into the install tree's cache once (what runs where the build
# below does not reach), then build the kernels a launch calls ahead of time into the install
# tree (rescue_sim.tools.aot_build: a run then starts without numba, half a second sooner).
set +u
# shellcheck disable=SC1091
source "$here/ros2_ws/install/setup.bash"
set -u
RESCUE_SIM_JIT=1 python -m rescue_sim.apps.warmup
if ! python -m rescue_sim.tools.aot_build; then
  echo "build: the ahead-of-time kernels did not build; runs compile them with numba" >&2
fi
