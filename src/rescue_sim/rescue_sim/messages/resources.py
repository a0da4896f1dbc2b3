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

"""Files the package ships, found the same way installed or in the source tree (ROS-free)."""
from __future__ import annotations

from pathlib import Path


def default_scenario_path() -> str:
    """Return the installed config/default.yaml (or the source tree's)."""
    try:
        from ament_index_python.packages import get_package_share_directory
        p = Path(get_package_share_directory('rescue_sim')) / 'config' / 'default.yaml'
        if p.exists():
            return str(p)
    except Exception:  # noqa: BLE001 - not installed: use the source tree
        pass
    return str(Path(__file__).resolve().parents[2] / 'config' / 'default.yaml')
