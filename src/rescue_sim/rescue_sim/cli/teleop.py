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

r"""
``rescue-sim teleop``: the winch, the release and the helm from a terminal.

In the way of teleop_twist_keyboard: one key, one action, read raw from a TTY. When stdin is
not a TTY it reads one key a line (the line's first character; ``space`` for the space bar),
and a line ``wait SECONDS`` pauses, so a script can drive it::

    printf 'd\nwait 5\ns\nq\n' | rescue-sim teleop

Every command is checked by the station's rules (rescue_sim.station.commands) and sent the
way the station page sends it (rescue_sim.nodes.command_outlet): /winch/operator
(rescue_msgs/WinchCommand), /winch/brake (std_msgs/Float64) and /boat/helm
(rescue_msgs/BoatHelm), or a call of /winch/release, /winch/arm_on_load, /painter/release or
/winch/hook_on. A refusal, the checks' or the service's, is printed.
"""
from __future__ import annotations

import argparse
import os
import select
import sys
import time

SPEED_STEP = 0.1
LEVER_STEP = 0.1
THROTTLE_STEP = 0.1
STEER_STEP = 0.1
#: How long [s] a service command waits for its answer.
ANSWER_WAIT = 6.0


def _clip(value: float, lo: float, hi: float) -> float:
    return round(min(hi, max(lo, value)), 3)


class Teleop:
    """The key table (:data:`KEYS`) and the state its keys step (speed, lever, throttle, helm)."""

    def __init__(self, limits):
        self.limits = limits
        self.speed = limits.lowering_speed
        self.lever = 0.0
        self.throttle = 0.0
        self.steering = 0.0

    def command(self, key: str) -> dict:
        """Return the station command of a key ('quit', 'help' and 'info' stay here)."""
        for keys, _, _, action in KEYS:
            if key in keys:
                return action(self, key)
        return {'cmd': 'info', 'text': f'key {key!r}: not bound (h for help)'}

    # -- the keys' actions (KEYS) ----------------------------------------------------------
    def lower(self, key):
        return {'cmd': 'lower', 'speed': self.speed}

    def hoist(self, key):
        return {'cmd': 'hoist', 'speed': min(self.speed, self.limits.hoist_speed)}

    def step_speed(self, key):
        step = SPEED_STEP if key == '+' else -SPEED_STEP
        self.speed = _clip(self.speed + step, SPEED_STEP, self.limits.max_speed)
        return {'cmd': 'info', 'text': f'speed {self.speed:.2f} m/s (next d or u)'}

    def step_lever(self, key):
        step = LEVER_STEP if key == 'b' else -LEVER_STEP
        self.lever = 0.0 if key == '0' else _clip(self.lever + step, 0.0, 1.0)
        return {'cmd': 'brake', 'lever': self.lever}

    def recover(self, key):
        return {'cmd': 'recover', 'speed': min(self.speed, self.limits.hoist_speed),
                'lift_on_crest': True}

    def step_throttle(self, key):
        step = THROTTLE_STEP if key == 'i' else -THROTTLE_STEP
        self.throttle = _clip(self.throttle + step, -1.0, 1.0)
        return self._helm()

    def steer(self, key):
        m = self.limits.max_steering
        self.steering = _clip(self.steering + (STEER_STEP if key == 'j' else -STEER_STEP), -m, m)
        return self._helm()

    def stop(self, key):
        self.throttle = self.steering = 0.0
        return self._helm()

    def _helm(self):
        return {'cmd': 'helm', 'throttle': self.throttle, 'steering': self.steering}


def _say(cmd: str):
    """Return a key action that makes the station command ``cmd`` with no fields."""
    return lambda pad, key: {'cmd': cmd}


#: The keys, one row each: (keys, group, words for the help, action). The help and the
#: dispatch (Teleop.command) both read this table.
KEYS = (
    ('d', 'winch', 'd lower', Teleop.lower),
    ('u', 'winch', 'u hoist', Teleop.hoist),
    ('s ', 'winch', 's / space hold', _say('hold')),
    ('+-', 'winch', '+ / - speed +-0.1 m/s', Teleop.step_speed),
    ('bv0', 'brake', 'b lift the lever a step (+0.1)   v apply a step (-0.1)   0 apply fully',
     Teleop.step_lever),
    ('r', 'release', 'r operate the release', _say('release')),
    ('o', 'release', 'o arm the on-load override (step one of two)', _say('arm_on_load')),
    ('i,', 'helm', 'i throttle +0.1   , throttle -0.1', Teleop.step_throttle),
    ('jl', 'helm', 'j steer to port   l steer to starboard', Teleop.steer),
    ('k', 'helm', 'k stop (throttle 0, rudder amidships)', Teleop.stop),
    ('p', 'helm', 'p let the painter go', _say('painter_release')),
    ('c', 'recovery', 'c hook on', _say('hook_on')),
    ('y', 'recovery', 'y recover (hoist to the stow, lifting on a crest)', Teleop.recover),
    ('h?', 'other', 'h or ? this help', _say('help')),
    ('q', 'other', 'q quit', _say('quit')),
)


def help_text() -> str:
    """Return the help: the key table's words, a line per group."""
    groups: dict[str, list[str]] = {}
    for _, group, words, _ in KEYS:
        groups.setdefault(group, []).append(words)
    lines = ['rescue_sim teleop: keys']
    for group, words in groups.items():
        line = f'  {group:8s} {words[0]}'
        for w in words[1:]:
            if len(line) + 3 + len(w) > 90:
                lines.append(line)
                line = ' ' * 11 + w
            else:
                line += '   ' + w
        lines.append(line)
    return '\n'.join(lines) + '\n'


HELP = help_text()


def _keys_tty(fd: int, wait):
    """Yield keys read raw from a TTY; ``wait(seconds)`` spins ROS while no key is there."""
    import termios
    import tty
    old = termios.tcgetattr(fd)
    try:
        tty.setcbreak(fd)
        while True:
            if select.select([fd], [], [], 0.0)[0]:
                ch = os.read(fd, 1).decode(errors='replace')
                if ch in ('\x03', '\x04'):       # Ctrl-C, Ctrl-D
                    yield 'q'
                    return
                yield ch
            else:
                wait(0.05)
    finally:
        termios.tcsetattr(fd, termios.TCSADRAIN, old)


def _keys_lines(stream, wait):
    """Yield one key a line; ``wait SECONDS`` lines spin ROS for that long."""
    for line in stream:
        text = line.strip()
        if not text:
            continue
        if text.startswith('wait'):
            try:
                wait(float(text.split()[1]))
            except (IndexError, ValueError):
                print(f'teleop: {text!r}: wait needs seconds, e.g. "wait 2.5"', file=sys.stderr)
            continue
        yield ' ' if text == 'space' else text[0]
    yield 'q'


def run(scenario: str) -> int:
    """Run the teleop until q (or the end of a non-TTY stdin)."""
    import rclpy
    from rclpy.node import Node
    from rescue_msgs.msg import SimStatus, SlingState

    from ..model import load_scenario, ScenarioError
    from ..nodes.command_outlet import CommandOutlet, DISCOVERY_WAIT
    from ..nodes.common import QOS
    from ..station.commands import Limits, parse, StationError
    try:
        limits = Limits.from_scenario(load_scenario(scenario))
    except (ScenarioError, OSError) as exc:
        print(f'teleop: cannot load scenario {scenario}: {exc}', file=sys.stderr)
        return 2
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    rclpy.init()
    node = Node('teleop')
    latest = {}
    node.create_subscription(SimStatus, '/sim/status', lambda m: latest.update(status=m),
                             QOS['reliable'])
    node.create_subscription(SlingState, '/sling/state', lambda m: latest.update(sling=m),
                             QOS['sensor'])
    outlet = CommandOutlet(node)

    def wait(seconds: float) -> None:
        end = time.monotonic() + seconds
        while True:
            rclpy.spin_once(node, timeout_sec=max(0.0, min(0.05, end - time.monotonic())))
            if time.monotonic() >= end:
                return

    def send(name: str, args: dict) -> str:
        """Send a checked command once its topic or service is there; return its answer."""
        end = time.monotonic() + DISCOVERY_WAIT
        where, ready = outlet.endpoint(name)
        while not ready and time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=0.05)
            where, ready = outlet.endpoint(name)
        if not ready:
            return f'{name}: nothing serves {where} (is the node that owns it running?)'
        answers = []
        outlet.send(name, args, lambda ok, message: answers.append(message))
        end = time.monotonic() + ANSWER_WAIT
        while not answers and time.monotonic() < end:
            rclpy.spin_once(node, timeout_sec=0.05)
        return answers[0] if answers else f'{name}: no answer'

    def status_line() -> str:
        st, sl = latest.get('status'), latest.get('sling')
        if st is None:
            return 'no /sim/status yet'
        extra = f', tension {sl.tension / 1e3:.1f} kN, hook {sl.hook_state}' if sl else ''
        return (f't = {st.sim_time:.2f} s, {st.phase}, keel {st.height_above_water:+.2f} m '
                f'above water{extra}')

    pad = Teleop(limits)
    tty_in = sys.stdin.isatty()
    print(HELP if tty_in else 'teleop: reading one key a line from stdin')
    wait(0.5)                              # discovery: let the subscribers see us
    keys = _keys_tty(sys.stdin.fileno(), wait) if tty_in else _keys_lines(sys.stdin, wait)
    try:
        for key in keys:
            cmd = pad.command(key)
            name = cmd['cmd']
            if name == 'quit':
                break
            if name == 'help':
                print(HELP)
                continue
            if name == 'info':
                print(f'teleop: {cmd["text"]}')
                continue
            try:
                name, args = parse(cmd, limits)
            except StationError as exc:
                print(f'teleop: refused: {exc}')
                continue
            said = send(name, args)
            wait(0.05)
            print(f'teleop: {said} | {status_line()}')
    except KeyboardInterrupt:
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
    print(f'teleop: quit | {status_line()}')
    return 0


def main(argv=None) -> int:
    """Entry point of lib/rescue_sim/teleop and ``rescue-sim teleop``."""
    from ..messages.resources import default_scenario_path
    parser = argparse.ArgumentParser(prog='teleop', description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--scenario', default=default_scenario_path(),
                        help='scenario YAML (winch and helm limits)')
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    return run(args.scenario)


if __name__ == '__main__':
    sys.exit(main())
