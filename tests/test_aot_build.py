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

"""The installed ahead-of-time kernels: built by `make build`, taken, and numba's numbers."""
import glob
import json
import os
import subprocess
import sys

from ament_index_python.packages import get_package_prefix

# Three launches (free flight, faults with contacts, an impact on the ship's side), a
# recorded headless run and the bag worker's side of one (its rows read-only), in a fresh
# process: the hash of every output, whether numba was imported, and which kernels ran
# numba's code.
SCRIPT = '''
import hashlib, json, sys, tempfile
from pathlib import Path
from rescue_sim.apps.runner import run_headless
from rescue_sim.messages.resources import default_scenario_path
from rescue_sim.model import _jit, load_scenario, Simulation, with_overrides
from rescue_sim.tools.aot_build import LAUNCHES, record_as_the_worker
base = load_scenario(default_scenario_path())
found = {}
for name in ('default', 'faults', 'impact'):
    sc = with_overrides(base, LAUNCHES[name])
    sim = Simulation(sc)
    h = hashlib.sha256()
    for _ in range(int(20 * sc.output_rate)):
        o = sim.advance()
        h.update(o.row.tobytes())
        h.update(repr((o.phase, o.hook_state, o.winch_mode, o.active_faults)).encode())
        h.update(repr(sim.take_events()).encode())
    found[name] = h.hexdigest()
with tempfile.TemporaryDirectory() as tmp:
    summary = run_headless(base, bag=Path(tmp) / 'bag', duration=5.0)
    record_as_the_worker(with_overrides(base, LAUNCHES['faults']), Path(tmp) / 'rows', 20.0)
found['messages'] = summary.messages
found['numba'] = 'numba' in sys.modules
found['numba_kernels'] = sorted(k.__name__ for k in _jit.kernels() if k._dispatcher is not None)
found['built'] = _jit.aot_build() is not None
print(json.dumps(found))
'''


def _installed_env(**extra) -> dict:
    """This environment with the install tree's rescue_sim first on the path, and ``extra``."""
    prefix = get_package_prefix('rescue_sim')
    site = glob.glob(os.path.join(prefix, 'lib', 'python3*', 'site-packages'))[0]
    return {**os.environ, 'PYTHONPATH': site + os.pathsep + os.environ.get('PYTHONPATH', ''),
            **extra}


def _run(**env) -> dict:
    done = subprocess.run([sys.executable, '-c', SCRIPT], env=_installed_env(**env),
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr[-3000:]
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_the_install_holds_an_up_to_date_build():
    code = ('import sys; from rescue_sim.tools import aot_build as aot; '
            'sys.exit(0 if aot.up_to_date() else 1)')
    assert subprocess.run([sys.executable, '-c', code], env=_installed_env()).returncode == 0, \
        'make build did not leave an ahead-of-time build of these sources in the install tree'


def test_launches_run_without_numba_and_give_numbas_numbers():
    built = _run()
    jit = _run(RESCUE_SIM_JIT='1')
    assert built['built'] and not jit['built']
    # The build ran everything: numba was never imported, no kernel ran numba's code.
    assert built['numba'] is False and built['numba_kernels'] == []
    assert jit['numba'] is True and 'multirate_step' in jit['numba_kernels']
    # The same compiled laws: every output bit for bit the same, and the same bag.
    for name in ('default', 'faults', 'impact'):
        assert built[name] == jit[name], name
    assert built['messages'] == jit['messages'] and built['messages']['/boat/pose'] > 0
