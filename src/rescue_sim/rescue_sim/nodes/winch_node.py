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
``winch`` node: the single point of control of the davit winch and the release hook.

- /winch/operator (rescue_msgs/WinchCommand): operator tools; checked, then forwarded;
- /winch/release (std_srvs/Trigger): operate the release handle (refused unless the hook
  reads ``armed``, the hydrostatic interlock seeing the boat waterborne, or ``override``);
- /winch/arm_on_load (std_srvs/Trigger): arm the on-load override, the first of the two
  deliberate actions of an on-load release (refused unless ``winch.on_load_release``);
- /winch/brake (std_msgs/Float64): a trainee on the brake lever; the node stops repeating its
  setpoint until the next command (the physics node reads the lever itself);
- /recover_boat (rescue_msgs/action/RecoverBoat): recover a hooked-on boat (the core runs
  take-up, lift-off on a crest when asked, hoist to winch.stow_payout, hold; the action
  follows the phases to ``stowed`` and reports the peak tension); /winch/hook_on is served
  by the physics node (it needs the geometry);
- /lower_boat (rescue_msgs/action/LowerBoat): autopilot scripts; lowers to the water and
  optionally releases, with feedback and cancel. A goal whose speed is NaN, infinite,
  negative or over winch.max_speed is rejected (the log names the field; exactly 0 means the
  scenario's speed). A new goal preempts the running one, which ends aborted with a message;
  goals and cancels are answered at once while a goal runs (the action awaits, it does not
  block the executor);
- publishes /winch/command for the physics node; reads /sim/status, /sling/state, /contact.
"""
from __future__ import annotations

import sys
import threading
import time

import rclpy
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.clock import Clock, ClockType
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.serialization import deserialize_message
from rclpy.task import Future
from rescue_msgs.action import LowerBoat, RecoverBoat
from rescue_msgs.msg import ContactEvent, SimStatus, SlingState, WinchCommand
from std_msgs.msg import Float64
from std_srvs.srv import Trigger

from .common import describe, LATEST, QOS, spin_until_shutdown
from ..messages.resources import default_scenario_path
from ..model import load_scenario, ScenarioError
from ..model.inputs import winch_command_error
from ..model.procedures import lowering_step, recovery_done
from ..model.release_gear import arm_refusal, release_refusal

POLL = 0.02          # [s] wall time between checks inside the action
REPEAT = 0.2         # [s] the current setpoint is re-sent this often (late joiners, restarts)
RELEASE_WAIT = 3.0   # [s] wall time the release service waits for the physics to confirm


class WinchNode(Node):
    """Validate and forward winch commands; run the LowerBoat action."""

    def __init__(self):
        super().__init__('winch')
        path = self.declare_parameter('scenario', default_scenario_path(),
                                      describe('scenario YAML file (winch limits)',
                                               read_only=True)).value
        path = path or default_scenario_path()
        self.timeout = self.declare_parameter(
            'action_timeout', 600.0, describe('simulated seconds before a LowerBoat goal '
                                              'aborts', lo=1.0, hi=1e5)).value
        try:
            self.scenario = load_scenario(path)
        except (ScenarioError, OSError) as exc:
            self.get_logger().fatal(f'cannot load scenario {path}: {exc}')
            raise SystemExit(2) from None
        self.cfg = self.scenario.winch
        group = ReentrantCallbackGroup()
        self.cmd_pub = self.create_publisher(WinchCommand, '/winch/command', QOS['reliable'])
        self.create_subscription(WinchCommand, '/winch/operator', self.on_operator,
                                 QOS['reliable'], callback_group=group)
        # The physics' state arrives every step (500 a second at 500 Hz) and is read a few
        # times a second: taken as bytes, deserialized when read (status, sling below).
        # Only the newest matters (depth 1): an executor that wakes less often than the
        # physics steps takes one message a wake, not a backlog.
        quiet = SubscriptionEventCallbacks(use_default_callbacks=False)
        self.create_subscription(SimStatus, '/sim/status', self.on_status, LATEST['reliable'],
                                 callback_group=group, raw=True, event_callbacks=quiet)
        self.create_subscription(SlingState, '/sling/state', self.on_sling, LATEST['sensor'],
                                 callback_group=group, raw=True, event_callbacks=quiet)
        self.create_subscription(ContactEvent, '/contact', self.on_contact, QOS['reliable'],
                                 callback_group=group)
        self.create_service(Trigger, '/winch/release', self.on_release, callback_group=group)
        self.create_service(Trigger, '/winch/arm_on_load', self.on_arm_on_load,
                            callback_group=group)
        self.create_subscription(Float64, '/winch/brake', self.on_brake, QOS['reliable'],
                                 callback_group=group)
        self._steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.action = ActionServer(self, LowerBoat, '/lower_boat', self.execute,
                                   goal_callback=self.on_goal, cancel_callback=self.on_cancel,
                                   handle_accepted_callback=self.on_accepted,
                                   callback_group=group)
        self.recover_action = ActionServer(
            self, RecoverBoat, '/recover_boat', self.execute_recovery,
            goal_callback=self.on_recover_goal, cancel_callback=self.on_cancel,
            handle_accepted_callback=self.on_accepted, callback_group=group)
        self.active_goal = None      # the LowerBoat goal that owns the winch
        self.lock = threading.Lock()
        self.setpoint: tuple[int, float] | None = None
        self.create_timer(REPEAT, self.repeat, callback_group=group)
        self._status_raw: bytes | None = None
        self._status: SimStatus | None = None
        self._sling_raw: bytes | None = None
        self._sling: SlingState | None = None
        self.contacts = 0
        self.max_force = 0.0

    def destroy_node(self):
        self.action.destroy()
        self.recover_action.destroy()
        return super().destroy_node()

    # -- state from the physics ----------------------------------------------------------
    def on_status(self, raw: bytes) -> None:
        with self.lock:
            self._status_raw, self._status = raw, None

    def on_sling(self, raw: bytes) -> None:
        with self.lock:
            self._sling_raw, self._sling = raw, None

    @property
    def status(self) -> SimStatus | None:
        """Return the last SimStatus (None before the first), deserialized when read."""
        if self._status is None and self._status_raw is not None:
            self._status = deserialize_message(self._status_raw, SimStatus)
        return self._status

    @property
    def sling(self) -> SlingState | None:
        """Return the last SlingState (None before the first), deserialized when read."""
        if self._sling is None and self._sling_raw is not None:
            self._sling = deserialize_message(self._sling_raw, SlingState)
        return self._sling

    def on_contact(self, msg: ContactEvent) -> None:
        with self.lock:
            if msg.phase == ContactEvent.COMPRESSION:
                self.contacts += 1
            self.max_force = max(self.max_force, msg.peak_force)

    # -- commands ----------------------------------------------------------------------
    def check(self, mode: int, speed: float) -> str:
        """Return '' when the command is within limits, else the reason (naming the field)."""
        return winch_command_error(mode, speed, self.cfg.max_speed)

    def send(self, mode: int, speed: float = 0.0, lift_on_crest: bool = False) -> None:
        """Make (mode, speed) the setpoint and publish it now (and every REPEAT s)."""
        with self.lock:
            self.setpoint = (mode, float(speed), bool(lift_on_crest))
        self._publish(mode, speed, lift_on_crest)

    def _publish(self, mode: int, speed: float, lift_on_crest: bool = False) -> None:
        msg = WinchCommand(mode=mode, speed=float(speed), lift_on_crest=bool(lift_on_crest))
        msg.header.stamp = self.get_clock().now().to_msg()
        self.cmd_pub.publish(msg)

    def repeat(self) -> None:
        """
        Re-send the setpoint.

        A command is a state, so a late or restarted physics node still gets it. A release
        is repeated until the hook reports released.
        """
        with self.lock:
            sp, sling = self.setpoint, self.sling
            if sp is not None and sp[0] == WinchCommand.RELEASE and sling is not None \
                    and sling.hook_state == 'released':
                sp = self.setpoint = (WinchCommand.HOLD, 0.0, False)
        if sp is not None:
            self._publish(*sp)

    def on_brake(self, msg: Float64) -> None:
        """Stop repeating the setpoint until the next command: a trainee took the brake lever."""
        with self.lock:
            self.setpoint = None

    def on_operator(self, msg: WinchCommand) -> None:
        why = self.check(msg.mode, msg.speed)
        if why:
            self.get_logger().warning(f'operator command refused: {why}')
            return
        self.send(msg.mode, msg.speed, msg.lift_on_crest)

    async def sleep(self, seconds: float) -> None:
        """Yield to the executor for ``seconds`` of wall time (a one-shot steady timer)."""
        fut = Future()

        def wake():
            if not fut.done():
                fut.set_result(None)
        timer = self.create_timer(seconds, wake, clock=self._steady)
        try:
            await fut
        finally:
            self.destroy_timer(timer)

    async def on_release(self, request, response):
        with self.lock:
            sling = self.sling
        state = sling.hook_state if sling is not None else 'locked'
        if state == 'released':
            response.success, response.message = True, 'hook already released'
            return response
        why = release_refusal(state, self.cfg)
        if why:
            response.success, response.message = False, why
            return response
        self.send(WinchCommand.RELEASE)
        ok = await self._wait_hook('released')
        if not ok:
            self.send(WinchCommand.HOLD)      # stop operating the handle; the trainee retries
        response.success = ok
        response.message = 'hook released' if ok else \
            'release handle operated but the hook did not open (see /instructor/events)'
        return response

    async def on_arm_on_load(self, request, response):
        with self.lock:
            sling = self.sling
        why = arm_refusal(sling.hook_state if sling is not None else 'locked', self.cfg)
        if why:
            response.success, response.message = False, why
            return response
        self._publish(WinchCommand.ARM_ON_LOAD, 0.0)
        ok = await self._wait_hook('override', 'armed', 'released')
        response.success = ok
        response.message = 'on-load override armed: /winch/release now opens the hook on ' \
            'load' if ok else 'physics did not confirm the override'
        return response

    async def _wait_hook(self, *states: str) -> bool:
        """Wait up to RELEASE_WAIT wall seconds for the hook to report one of ``states``."""
        deadline = time.monotonic() + RELEASE_WAIT
        while time.monotonic() < deadline:
            with self.lock:
                if self.sling is not None and self.sling.hook_state in states:
                    return True
            await self.sleep(POLL)
        return False

    # -- action ------------------------------------------------------------------------
    def goal_speed(self, goal) -> tuple[float, str]:
        """Return the goal's lowering speed (0 = the scenario's) and '' or the refusal."""
        speed = goal.speed
        if speed == 0.0:
            speed = self.scenario.lowering_speed()
        return speed, self.check(WinchCommand.LOWER, speed)

    def on_goal(self, goal) -> GoalResponse:
        _, why = self.goal_speed(goal)
        if why:
            self.get_logger().warning(f'LowerBoat goal rejected: {why}')
            return GoalResponse.REJECT
        return GoalResponse.ACCEPT

    def on_accepted(self, goal_handle) -> None:
        """Make the new goal the winch's owner (a running one sees it and aborts), run it."""
        with self.lock:
            self.active_goal = goal_handle
        goal_handle.execute()

    def on_cancel(self, goal_handle) -> CancelResponse:
        return CancelResponse.ACCEPT

    async def execute(self, goal_handle):
        goal = goal_handle.request
        speed, _ = self.goal_speed(goal)
        with self.lock:
            contacts0, self.max_force = self.contacts, 0.0
            t0 = self.status.sim_time if self.status else 0.0
        self.send(WinchCommand.LOWER, speed)
        released_sent = False
        result = LowerBoat.Result()
        while rclpy.ok():
            with self.lock:
                status, sling = self.status, self.sling
                contacts, max_force = self.contacts - contacts0, self.max_force
            if self._interrupted(goal_handle, result, status, t0):
                break
            if status is not None:
                fb = LowerBoat.Feedback(height_above_water=status.height_above_water,
                                        tension=sling.tension if sling else 0.0,
                                        phase=status.phase)
                goal_handle.publish_feedback(fb)
                result.duration = status.sim_time - t0
                step = lowering_step(status.phase, goal.release_when_waterborne,
                                     released_sent)
                if step.release:
                    self.send(WinchCommand.RELEASE)
                    released_sent = True
                if step.done:
                    goal_handle.succeed()
                    result.success = True
                    result.message = step.message
                    break
            await self.sleep(POLL)
        result.contacts, result.max_contact_force = int(contacts), float(max_force)
        return result

    # -- recovery ----------------------------------------------------------------------
    def on_recover_goal(self, goal) -> GoalResponse:
        speed = goal.hoist_speed if goal.hoist_speed != 0.0 else self.cfg.hoist_speed
        why = self.check(WinchCommand.RECOVER, speed)
        if why:
            self.get_logger().warning(f'RecoverBoat goal rejected: hoist_{why}')
            return GoalResponse.REJECT
        return GoalResponse.ACCEPT

    async def execute_recovery(self, goal_handle):
        """Send RECOVER (the core runs the sequence) and follow the phases to ``stowed``."""
        goal = goal_handle.request
        speed = goal.hoist_speed if goal.hoist_speed != 0.0 else self.cfg.hoist_speed
        deadline = time.monotonic() + RELEASE_WAIT
        while self.sling is None and time.monotonic() < deadline:
            await self.sleep(POLL)                 # the first /sling/state after a start
        with self.lock:
            t0 = self.status.sim_time if self.status else 0.0
            hooked = self.sling is not None and self.sling.hooked
        result = RecoverBoat.Result()
        if not hooked:
            goal_handle.abort()
            result.success = False
            result.message = 'the hook is not on: /winch/hook_on first'
            return result
        self.send(WinchCommand.RECOVER, speed, goal.lift_on_crest)
        while rclpy.ok():
            with self.lock:
                status, sling = self.status, self.sling
            if sling is not None:
                result.peak_tension = sling.peak_tension
                result.peak_over_weight = sling.peak_over_weight
                result.slack_taut_events = sling.slack_taut_events
            if self._interrupted(goal_handle, result, status, t0):
                break
            if status is not None:
                goal_handle.publish_feedback(RecoverBoat.Feedback(
                    height_above_water=status.height_above_water,
                    tension=sling.tension if sling else 0.0, phase=status.phase))
                result.duration = status.sim_time - t0
                if recovery_done(status.phase):
                    self.send(WinchCommand.HOLD)
                    goal_handle.succeed()
                    result.success = True
                    result.message = (f'boat stowed; peak tension {result.peak_over_weight:.2f}'
                                      " x the boat's weight")
                    break
                if status.phase == 'released':
                    goal_handle.abort()
                    result.success, result.message = False, 'the hook opened'
                    break
            await self.sleep(POLL)
        return result

    def _interrupted(self, goal_handle, result, status, t0: float) -> bool:
        """End a goal preempted, canceled, faulted or out of time; return True if it ended."""
        with self.lock:
            preempted = self.active_goal is not goal_handle
        why = ''
        if preempted:
            goal_handle.abort()
            why = 'preempted by a newer goal (LowerBoat or RecoverBoat)'
        elif goal_handle.is_cancel_requested:
            self.send(WinchCommand.HOLD)
            goal_handle.canceled()
            why = 'canceled; winch holding'
        elif status is not None and status.phase == 'fault':
            goal_handle.abort()
            why = f'fault: {status.message}'
        elif status is not None and status.sim_time - t0 > self.timeout:
            self.send(WinchCommand.HOLD)
            goal_handle.abort()
            why = 'timed out; winch holding'
        if why:
            result.success, result.message = False, why
        return bool(why)


def main(args=None) -> int:
    """
    Run the winch node on a SingleThreadedExecutor.

    The action and the release service wait by awaiting timers (coroutine callbacks), so one
    thread serves goals, cancels and topics while goals run; a MultiThreadedExecutor would
    cost a Python process's timing dearly (bringup measures it).
    """
    rclpy.init(args=args)
    node = None
    try:
        node = WinchNode()
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        spin_until_shutdown(executor)
    except KeyboardInterrupt:
        pass
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
