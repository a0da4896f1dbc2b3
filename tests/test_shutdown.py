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

"""SIGTERM or SIGINT to bringup --processes or rescue-sim launch: no child outlives its parent."""
import os
from pathlib import Path
import signal
import socket
import subprocess
import sys

import pytest

from conftest import executable, spin_until


def _children(pid: int) -> list[int]:
    """Return the pids whose parent is pid (from /proc)."""
    out = []
    for entry in Path('/proc').iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / 'stat').read_text().rsplit(')', 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid:
                out.append(int(entry.name))
    return out


def _alive(pid: int) -> bool:
    try:
        state = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0]
    except OSError:
        return False
    return state != 'Z'


def _reap(parent, kids: list[int]) -> None:
    """Kill the parent and its children still alive: a failed check leaves no orphans."""
    kids = kids or _children(parent.pid)
    if parent.poll() is None:
        parent.kill()
    for k in kids:
        if _alive(k):
            os.kill(k, signal.SIGKILL)


def _start(args, tmp_path, name):
    env = dict(os.environ)
    assert env['ROS_AUTOMATIC_DISCOVERY_RANGE'] == 'LOCALHOST'
    log = open(tmp_path / f'{name}.log', 'w')
    return subprocess.Popen(args, env=env, stdout=log, stderr=subprocess.STDOUT)


def _bringup_running(probe, tmp_path) -> tuple[subprocess.Popen, list[int]]:
    """Start ``bringup --processes``; return it and its three nodes once the physics runs."""
    from rescue_msgs.msg import SimStatus
    from rescue_sim.nodes.common import QOS
    status = []
    probe.create_subscription(SimStatus, '/sim/status', status.append, QOS['reliable'])
    parent = _start([executable('bringup'), '--processes'], tmp_path, 'bringup')
    try:
        assert spin_until(probe, lambda: len(status) > 5, 60.0), \
            (tmp_path / 'bringup.log').read_text()
        kids = _children(parent.pid)
        assert len(kids) == 3, kids                    # physics, wave, winch
    except BaseException:
        _reap(parent, [])
        raise
    return parent, kids


@pytest.mark.parametrize('sig', [signal.SIGTERM, signal.SIGINT])
def test_bringup_processes_passes_the_signal_on(ros_domain, probe, tmp_path, sig):
    parent, kids = _bringup_running(probe, tmp_path)
    try:
        parent.send_signal(sig)
        assert parent.wait(timeout=20.0) == 0
        assert not [k for k in kids if _alive(k)]
    finally:
        _reap(parent, kids)                # (a failed check left the three nodes running)


def test_bringup_processes_children_end_with_a_killed_parent(ros_domain, probe, tmp_path):
    # SIGKILL cannot be passed on: the children ask the kernel for a SIGTERM when it dies.
    import time
    parent, kids = _bringup_running(probe, tmp_path)
    try:
        parent.kill()
        parent.wait(timeout=10.0)
        deadline = time.monotonic() + 15.0
        while [k for k in kids if _alive(k)] and time.monotonic() < deadline:
            time.sleep(0.2)
        assert not [k for k in kids if _alive(k)]
    finally:
        _reap(parent, kids)


def test_launch_stops_its_nodes_on_sigterm(ros_domain, probe, tmp_path):
    from rescue_msgs.msg import SimStatus
    from rescue_sim.nodes.common import QOS
    status = []
    probe.create_subscription(SimStatus, '/sim/status', status.append, QOS['reliable'])
    bag = tmp_path / 'bag'
    with socket.socket() as sock:                      # a free port for the station
        sock.bind(('127.0.0.1', 0))
        port = sock.getsockname()[1]
    parent = _start([sys.executable, '-m', 'rescue_sim.cli.main', 'launch', '--bag', str(bag),
                     '--station-port', str(port)], tmp_path, 'launch')
    kids = []
    try:
        assert spin_until(probe, lambda: len(status) > 5, 60.0), \
            (tmp_path / 'launch.log').read_text()
        # (and the recorder's bag begun: a node stopped before it opened one leaves none)
        assert spin_until(probe, lambda: (tmp_path / 'bag.parts').exists(), 30.0), \
            (tmp_path / 'launch.log').read_text()
        kids = _children(parent.pid)
        assert len(kids) == 5, kids          # physics, wave, winch, recorder, station
        parent.send_signal(signal.SIGTERM)
        assert parent.wait(timeout=30.0) == 130
        assert not [k for k in kids if _alive(k)]
        assert (bag / 'metadata.yaml').exists()        # the recorder closed its bag
    finally:
        _reap(parent, kids)


def test_manual_launch_ends_on_ctrl_c_with_its_summary(ros_domain, probe, tmp_path):
    """`rescue-sim launch --manual` (make station) runs until SIGINT, then stops and sums up."""
    from rescue_msgs.msg import SimStatus
    from rescue_sim.nodes.common import QOS
    status = []
    probe.create_subscription(SimStatus, '/sim/status', status.append, QOS['reliable'])
    bag = tmp_path / 'bag'
    with socket.socket() as sock:
        sock.bind(('127.0.0.1', 0))
        port = sock.getsockname()[1]
    parent = subprocess.Popen(
        [sys.executable, '-m', 'rescue_sim.cli.main', 'launch', '--manual', '--bag', str(bag),
         '--station-port', str(port)], stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT, text=True)
    kids = []
    try:
        # a trainee's run of a few seconds (the recorder needs its discovery first)
        assert spin_until(probe, lambda: len(status) > 200, 60.0)
        kids = _children(parent.pid)
        assert len(kids) == 5, kids
        parent.send_signal(signal.SIGINT)
        out, _ = parent.communicate(timeout=60.0)
        assert parent.returncode == 0, out
        assert 'launch summary' in out and 'station at http://127.0.0.1:' in out
        assert "'station': 0" in out, out[-1500:]
        assert not [k for k in kids if _alive(k)]
        assert (bag / 'metadata.yaml').exists() and (bag / 'report.html').exists()
    finally:
        _reap(parent, kids)
