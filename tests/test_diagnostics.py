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

"""/diagnostics from the physics and recorder nodes: figures, levels, a fault as ERROR."""
from conftest import spin_until
import yaml


def _latest(msgs, name):
    for m in reversed(msgs):
        for s in m.status:
            if s.name == name:
                return s, {kv.key: kv.value for kv in s.values}
    return None, {}


def test_physics_and_recorder_report_on_diagnostics(nodes, probe, tmp_path):
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
    msgs = []
    probe.create_subscription(DiagnosticArray, '/diagnostics', msgs.append, 10)
    nodes.start('recorder', output=str(tmp_path / 'bag'))
    nodes.start('physics', winch_mode='hold', real_time_factor=1.0, rate=50.0)

    def settled():
        # The first one-second windows include the start-up (loading, discovery): wait for a
        # window at real time, then the report must say OK with its figures.
        kv = _latest(msgs, 'rescue_sim physics')[1]
        return int(kv.get('steps', '0')) > 0 and abs(float(kv['real_time_factor']) - 1) < 0.05
    assert spin_until(probe, settled, 60.0), nodes.log('physics')
    st, kv = _latest(msgs, 'rescue_sim physics')
    assert st.level == DiagnosticStatus.OK, st.message
    assert abs(float(kv['real_time_factor']) - 1.0) < 0.05
    assert 0 < float(kv['step_cost_p50_ms']) < 20.0          # a 50 Hz step in under its period
    assert float(kv['step_cost_p99_ms']) >= float(kv['step_cost_p50_ms'])
    assert int(kv['overruns']) <= int(kv['steps'])

    def recorded():
        kv = _latest(msgs, 'rescue_sim recorder')[1]
        return int(kv.get('written', '0')) > 50 and int(kv.get('written /sim/status', '0')) > 10
    assert spin_until(probe, recorded, 30.0), nodes.log('recorder')
    st, kv = _latest(msgs, 'rescue_sim recorder')
    assert st.level == DiagnosticStatus.OK and kv['dropped'] == '0'
    assert int(kv['written /sim/status']) > 10


def test_a_lagging_and_a_faulted_physics_are_warn_and_error(nodes, probe, tmp_path):
    from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
    msgs = []
    probe.create_subscription(DiagnosticArray, '/diagnostics', msgs.append, 10)
    # Asked for 1000 times real time, no machine keeps up: WARN with the lag.
    nodes.start('physics', winch_mode='hold', real_time_factor=1000.0, rate=500.0)
    assert spin_until(probe, lambda: (_latest(msgs, 'rescue_sim physics')[0] or
                                      DiagnosticStatus()).level == DiagnosticStatus.WARN,
                      60.0), nodes.log('physics')
    assert 'behind real time' in _latest(msgs, 'rescue_sim physics')[0].message
    nodes.stop_all()
    msgs.clear()
    bad = tmp_path / 'diverge.yaml'
    bad.write_text(yaml.safe_dump({'integrator': 'verlet', 'step': 0.01,
                                   'sea': {'spectrum': 'calm'}}))
    nodes.start('physics', scenario=str(bad), real_time_factor=4.0)
    assert spin_until(probe, lambda: (_latest(msgs, 'rescue_sim physics')[0] or
                                      DiagnosticStatus()).level == DiagnosticStatus.ERROR,
                      60.0), nodes.log('physics')
    assert 'fault' in _latest(msgs, 'rescue_sim physics')[0].message
