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
    return str(Path(__file__).resolve().parents[1] / 'config' / 'default.yaml')
