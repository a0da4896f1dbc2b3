# Copyright 2026 rescue_sim developers
#
# Licensed under the Apache License, Version 2.0 (the "License");
# you may not use this file except in compliance with the License.
# You may obtain a copy of the License at
#
#     http://www.apache.org/licenses/LICENSE-2.0
#
# Unless required by applicable law or agreed to in writing, software
# distributed under the License is distributed on an "AS IS" BASIS,
# WITHOUT WARRANTIES OR CONDITIONS OF ANY KIND, either express or implied.
# See the License for the specific language governing permissions and
# limitations under the License.

"""
``bringup``: physics, wave and winch (and the recorder) together.

In one process by default (the physics node on an executor thread of its own, the others on a
second single-threaded executor: see :func:`run_in_process`), or as separate processes with
``--processes`` (each one `lib/rescue_sim/<node>`, as ``ros2 run`` would start it); then
SIGINT or SIGTERM to bringup is passed on to every child, and bringup waits for them.
ROS arguments after ``--ros-args`` go to every node (e.g. ``-p scenario:=my.yaml``).
DDS stays on loopback: ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST is set when missing.
"""
from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import time

from ..apps.interrupts import Interrupts

NODES = ['physics', 'wave', 'winch']
#: In one process, the nodes beside the physics run at most one callback this often [s].
REST_PERIOD = 0.002


def executable(name: str) -> str:
    """Path of a rescue_sim executable, resolved like ``ros2 run`` does."""
    from ament_index_python.packages import get_package_prefix
    return os.path.join(get_package_prefix('rescue_sim'), 'lib', 'rescue_sim', name)


def loopback_env() -> dict:
    """Return the environment for child nodes, with discovery kept on this machine."""
    env = dict(os.environ)
    env.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    if env['ROS_AUTOMATIC_DISCOVERY_RANGE'] != 'LOCALHOST':
        print('bringup: ROS_AUTOMATIC_DISCOVERY_RANGE is not LOCALHOST; DDS may leave this '
              'machine', file=sys.stderr)
    return env


def _die_with_parent():
    """Return a pre-exec hook asking Linux for a SIGTERM when the parent dies (else None)."""
    try:
        import ctypes
        prctl = ctypes.CDLL(None, use_errno=True).prctl
    except (OSError, AttributeError):          # not Linux
        return None
    pr_set_pdeathsig = 1

    def hook() -> None:
        prctl(pr_set_pdeathsig, int(signal.SIGTERM), 0, 0, 0)
    return hook


def start_processes(names: list[str], ros_args: list[str], extra: dict | None = None
                    ) -> list[subprocess.Popen]:
    """
    Start each node as its own process; ``extra`` maps node -> more ros args.

    Each child is sent SIGTERM by the kernel if its parent dies (a SIGKILL it could not pass
    on), so no node outlives the process that started it.
    """
    procs = []
    hook = _die_with_parent()
    for name in names:
        args = [executable(name), '--ros-args', *ros_args, *(extra or {}).get(name, [])]
        procs.append(subprocess.Popen(args, env=loopback_env(), preexec_fn=hook))
    return procs


def stop_processes(procs: list[subprocess.Popen], timeout: float = 10.0) -> list[int]:
    """SIGINT each process, wait ``timeout`` [s] for all, kill what is left; the exit codes."""
    for p in procs:
        if p.poll() is None:
            p.send_signal(signal.SIGINT)
    deadline = time.monotonic() + timeout  # (one wait for all: a stuck child costs it once)
    codes = []
    for p in procs:
        try:
            codes.append(p.wait(timeout=max(0.0, deadline - time.monotonic())))
        except subprocess.TimeoutExpired:
            p.kill()
            codes.append(p.wait())
    return codes


def main(argv=None) -> int:
    argv = list(sys.argv if argv is None else argv)
    if '--ros-args' in argv:
        i = argv.index('--ros-args')
        own, ros_args = argv[1:i], argv[i + 1:]
    else:
        own, ros_args = argv[1:], []
    parser = argparse.ArgumentParser(prog='bringup', description=__doc__,
                                     formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    parser.add_argument('--processes', action='store_true', help='one process per node')
    parser.add_argument('--record', action='store_true', help='also start the recorder')
    parser.add_argument('--executor', choices=['split', 'multi'], default='split',
                        help='one process: physics on its own executor thread (split) or '
                             'all nodes on one MultiThreadedExecutor (multi, for comparison)')
    args = parser.parse_args(own)
    names = NODES + (['recorder'] if args.record else [])
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    if args.processes:
        Interrupts()                      # SIGTERM stops the children as Ctrl-C does
        procs = []
        try:
            procs = start_processes(names, ros_args)
            while all(p.poll() is None for p in procs):
                time.sleep(0.2)
        except KeyboardInterrupt:
            pass
        finally:
            signal.signal(signal.SIGTERM, signal.SIG_IGN)    # stopping: no second interrupt
            signal.signal(signal.SIGINT, signal.SIG_IGN)
            codes = stop_processes(procs)
        return max(codes) if codes else 0
    return run_in_process(names, ros_args, args.executor)


def run_in_process(names: list[str], ros_args: list[str], executor: str = 'split') -> int:
    """
    Spin the nodes in this process.

    ``split`` (default): the physics node on a SingleThreadedExecutor of its own thread, so
    its timer is served like in a process of its own, and the others on a second
    SingleThreadedExecutor (the winch's action awaits instead of blocking). ``multi``:
    everything on one MultiThreadedExecutor, the old layout (measured far slower: rclpy's
    multi-threaded executor holds the GIL from the physics thread; bench/run compares both).
    """
    import threading

    import rclpy
    from rclpy.executors import MultiThreadedExecutor, SingleThreadedExecutor

    from .common import spin_until_shutdown

    from .physics_node import PhysicsNode
    from .recorder_node import RecorderNode
    from .wave_node import WaveNode
    from .winch_node import WinchNode
    rclpy.init(args=['bringup', '--ros-args', *ros_args])
    nodes = {}
    thread = None
    try:
        classes = {'physics': PhysicsNode, 'wave': WaveNode, 'winch': WinchNode,
                   'recorder': RecorderNode}
        nodes = {n: classes[n]() for n in names}
        rest = SingleThreadedExecutor() if executor == 'split' else MultiThreadedExecutor()
        if executor == 'split' and 'physics' in nodes:
            own = SingleThreadedExecutor()
            own.add_node(nodes['physics'])
            thread = threading.Thread(target=spin_until_shutdown, args=(own,), daemon=True,
                                      name='physics')
            thread.start()
        for name, n in nodes.items():
            if not (executor == 'split' and name == 'physics'):
                rest.add_node(n)
        # The physics thread steps at up to 1000 Hz; the others take at most one callback
        # every REST_PERIOD so their rclpy executor does not take the GIL from it each step.
        spin_until_shutdown(rest, REST_PERIOD if executor == 'split' else 0.0)
    except KeyboardInterrupt:
        pass
    finally:
        for n in nodes.values():
            n.destroy_node()
        rclpy.try_shutdown()
        if thread is not None:
            thread.join(timeout=5.0)
    return 0


if __name__ == '__main__':
    sys.exit(main())
