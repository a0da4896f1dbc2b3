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

"""CSV export of a bag: one file per topic, one row per message, nested fields flattened."""
from __future__ import annotations

import csv
import dataclasses
from pathlib import Path

from ..messages.bag import read_messages


def flatten(msg, prefix: str = '') -> dict:
    """Flatten a rosbags message into {'pose.position.x': value, ...}."""
    out = {}
    if dataclasses.is_dataclass(msg):
        for f in dataclasses.fields(msg):
            if f.name == '__msgtype__':
                continue
            out.update(flatten(getattr(msg, f.name), f'{prefix}{f.name}.'))
        return out
    if isinstance(msg, (list, tuple)) or hasattr(msg, 'tolist'):
        items = msg.tolist() if hasattr(msg, 'tolist') else msg
        for i, item in enumerate(items):
            out.update(flatten(item, f'{prefix}{i}.'))
        return out
    out[prefix.rstrip('.')] = msg
    return out


def export_csv(bag: str | Path, folder: str | Path) -> list[Path]:
    """Write BAG's topics as CSV files into ``folder``; return their paths."""
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    rows: dict[str, list[dict]] = {}
    for topic, t_ns, msg in read_messages(bag):
        row = {'bag_time_ns': t_ns}
        row.update(flatten(msg))
        rows.setdefault(topic, []).append(row)
    paths = []
    for topic, items in sorted(rows.items()):
        cols: list[str] = []
        for r in items:
            cols.extend(k for k in r if k not in cols)
        path = folder / (topic.strip('/').replace('/', '_') + '.csv')
        with path.open('w', newline='') as fh:
            w = csv.DictWriter(fh, fieldnames=cols)
            w.writeheader()
            w.writerows(items)
        paths.append(path)
    return paths


__all__ = ['export_csv', 'flatten']
