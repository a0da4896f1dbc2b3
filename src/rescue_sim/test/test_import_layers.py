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

"""The package's layers point down: no import of a higher layer, no cycle (tools.import_layers)."""
from rescue_sim.tools import import_layers as layers


def test_every_module_is_in_a_layer_and_every_arrow_points_down():
    arrows = layers.import_graph()
    names = layers.modules()
    for module in names:
        layers.layer_of(module)                    # (raises for a folder in no layer)
    assert len(arrows) > 300                       # the graph was read, not empty
    bad = layers.violations(arrows)
    assert not bad, '\n'.join(bad)


def test_the_checker_finds_an_upward_arrow_and_a_cycle():
    arrows = [layers.Arrow('rescue_sim.model.boat', 'rescue_sim.messages.bag', 3, True),
              layers.Arrow('rescue_sim.messages.bag', 'rescue_sim.messages.cdr', 4, False),
              layers.Arrow('rescue_sim.messages.cdr', 'rescue_sim.messages.bag', 5, False)]
    bad = layers.violations(arrows)
    assert bad[0].startswith('rescue_sim.model.boat:3 imports rescue_sim.messages.bag inside a '
                             'function: layer model points up to messages')
    assert bad[1] == 'cycle of 2 modules: rescue_sim.messages.bag, rescue_sim.messages.cdr'


def test_imports_inside_functions_are_read(tmp_path):
    pkg = tmp_path / 'rescue_sim'
    (pkg / 'model').mkdir(parents=True)
    (pkg / 'messages').mkdir()
    for f in ('__init__.py', 'model/__init__.py', 'messages/__init__.py', 'messages/bag.py'):
        (pkg / f).write_text('')
    (pkg / 'model' / 'boat.py').write_text('def f():\n    from ..messages import bag\n')
    arrows = layers.import_graph(pkg)
    assert layers.Arrow('rescue_sim.model.boat', 'rescue_sim.messages.bag', 2, True) in arrows
    assert layers.violations(arrows)


def test_the_architecture_page_shows_the_layers():
    page = (layers.ROOT.parents[2] / 'docs' / 'architecture.md').read_text()
    for name, folders, _ in layers.LAYERS:
        for folder in folders:
            assert f'`{folder}/`' in page, folder
