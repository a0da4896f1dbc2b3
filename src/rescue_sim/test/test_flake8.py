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

"""ament_flake8 (max line length 99, google import order) over the package and its tests."""
from pathlib import Path

import pytest

PKG = Path(__file__).resolve().parents[1]


@pytest.mark.linter
def test_flake8():
    main = pytest.importorskip('ament_flake8.main').main_with_errors
    rc, errors = main(argv=[str(PKG / 'rescue_sim'), str(PKG / 'test'), '--linelength', '99'])
    assert rc == 0, f'{len(errors)} code style errors:\n' + '\n'.join(errors)
