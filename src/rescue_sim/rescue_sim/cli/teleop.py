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

HELP = """\
rescue_sim teleop: keys
  winch    d lower   u hoist   s / space hold   + / - speed +-0.1 m/s
  brake    b lift the lever a step (+0.1)   v apply a step (-0.1)   0 apply fully
  release  r operate the release   o arm the on-load override (step one of two)
  helm     i throttle +0.1   , throttle -0.1   j steer to port   l steer to starboard
           k stop (throttle 0, rudder amidships)   p let the painter go
  recovery c hook on   y recover (hoist to the stow, lifting on a crest)
  other    h or ? this help   q quit
"""

SPEED_STEP = 0.1
LEVER_STEP = 0.1
THROTTLE_STEP = 0.1
STEER_STEP = 0.1
#: How long [s] a service command waits for its answer.
ANSWER_WAIT = 6.0


class Teleop:
    """The key-to-command table and the state it steps (speed, lever, throttle, steering)."""

    def __init__(self, limits):
        self.limits = limits
        self.speed = limits.lowering_speed
        self.lever = 0.0
        self.throttle = 0.0
        self.steering = 0.0

    def command(self, key: str) -> dict | None:
        """Return the station command of a key ('quit', 'help' and 'info' stay here)."""
        lim = self.limits
        if key == 'd':
            return {'cmd': 'lower', 'speed': self.speed}
        if key == 'u':
            return {'cmd': 'hoist', 'speed': min(self.speed, lim.hoist_speed)}
        if key in ('s', ' '):
            return {'cmd': 'hold'}
        if key in '+-':
            step = SPEED_STEP if key == '+' else -SPEED_STEP
            self.speed = round(min(lim.max_speed, max(SPEED_STEP, self.speed + step)), 3)
            return {'cmd': 'info', 'text': f'speed {self.speed:.2f} m/s (next d or u)'}
        if key in 'bv0':
            self.lever = 0.0 if key == '0' else round(
                min(1.0, max(0.0, self.lever + (LEVER_STEP if key == 'b' else -LEVER_STEP))), 3)
            return {'cmd': 'brake', 'lever': self.lever}
        if key == 'r':
            return {'cmd': 'release'}
        if key == 'o':
            return {'cmd': 'arm_on_load'}
        if key == 'p':
            return {'cmd': 'painter_release'}
        if key == 'c':
            return {'cmd': 'hook_on'}
        if key == 'y':
            return {'cmd': 'recover', 'speed': min(self.speed, lim.hoist_speed),
                    'lift_on_crest': True}
        if key in 'i,jlk':
            if key == 'k':
                self.throttle = self.steering = 0.0
            elif key in 'i,':
                step = THROTTLE_STEP if key == 'i' else -THROTTLE_STEP
                self.throttle = round(min(1.0, max(-1.0, self.throttle + step)), 3)
            else:
                step = STEER_STEP if key == 'j' else -STEER_STEP
                m = lim.max_steering
                self.steering = round(min(m, max(-m, self.steering + step)), 3)
            return {'cmd': 'helm', 'throttle': self.throttle, 'steering': self.steering}
        if key in 'h?':
            return {'cmd': 'help'}
        if key == 'q':
            return {'cmd': 'quit'}
        return {'cmd': 'info', 'text': f'key {key!r}: not bound (h for help)'}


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
    from ..resources import default_scenario_path
    parser = argparse.ArgumentParser(prog='teleop', description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('--scenario', default=default_scenario_path(),
                        help='scenario YAML (winch and helm limits)')
    args = parser.parse_args(sys.argv[1:] if argv is None else argv)
    return run(args.scenario)


if __name__ == '__main__':
    sys.exit(main())
