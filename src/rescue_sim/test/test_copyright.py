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
The licence header of every source file, as ament_copyright checks it (ros2/examples' test).

ament_copyright has no PyPI wheel (the ROS 2 PyPI wheels this machine installs from lack it),
so where it is missing the same rule runs here: every non-empty Python file of the package,
its tests, the system tests, benchmarks and scripts starts (after a shebang) with a
``Copyright YEAR NAME`` line and the Apache-2.0 notice, package.xml's licence.
"""
from pathlib import Path
import re

import pytest

PKG = Path(__file__).resolve().parents[1]
REPO = PKG.parents[1]
APACHE = ('Licensed under the Apache License, Version 2.0 (the "License");',
          'http://www.apache.org/licenses/LICENSE-2.0',
          'limitations under the License.')


def header_errors(paths) -> list[str]:
    """Return one line per file whose header lacks the copyright line or the notice."""
    errors = []
    for path in paths:
        text = path.read_text()
        if not text.strip():
            continue                               # (an empty __init__.py has nothing to own)
        head = '\n'.join(text.splitlines()[:16])
        if not re.search(r'^# Copyright (19|20)\d\d(-\d{4})? \S', head, re.M):
            errors.append(f'{path}: no copyright line in its header')
        elif not all(line in head for line in APACHE):
            errors.append(f'{path}: no Apache-2.0 notice in its header')
    return errors


def _sources():
    folders = [PKG / 'rescue_sim', PKG / 'test', PKG / 'launch', REPO / 'tests', REPO / 'bench',
               REPO / 'scripts', REPO / 'validation']
    return sorted(p for f in folders if f.exists() for p in f.rglob('*.py'))


@pytest.mark.linter
def test_copyright():
    try:
        from ament_copyright.main import main
    except ImportError:
        errors = header_errors(_sources())
        assert not errors, '\n'.join(errors)
    else:
        assert main(argv=[str(PKG / 'rescue_sim'), str(PKG / 'test')]) == 0, 'Found errors'


def test_the_check_finds_a_missing_header(tmp_path):
    bare = tmp_path / 'bare.py'
    bare.write_text('"""A module."""\n')
    half = tmp_path / 'half.py'
    half.write_text('# Copyright 2026 someone\n"""A module."""\n')
    empty = tmp_path / 'empty.py'
    empty.write_text('')
    assert header_errors([bare, half, empty]) == [f'{bare}: no copyright line in its header',
                                                  f'{half}: no Apache-2.0 notice in its header']
