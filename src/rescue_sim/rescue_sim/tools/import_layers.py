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
The package's layers and its import graph, read from the source: every arrow must point down.

:data:`LAYERS` names the folders of each layer, lowest first. :func:`import_graph` parses every
module of the package (``ast``: module-level imports and those inside functions alike) and
returns its arrows to other modules of the package; :func:`violations` lists each arrow that
points to a higher layer and each cycle of modules. The test test_import_layers fails on any;
``python -m rescue_sim.tools.import_layers --write docs`` redraws docs/architecture.png and
the arrow table of docs/architecture.md from the same graph.
"""
from __future__ import annotations

import ast
from collections import Counter
from dataclasses import dataclass
from pathlib import Path
import sys

#: The layers, lowest first: (name, folders under rescue_sim/, what they hold).
LAYERS = (
    ('model', ('model',), 'the physics core: numpy and numba, nothing else of the package'),
    ('record', ('record',), "a run's record and its assessment (ROS-free)"),
    ('messages', ('messages',), 'messages and their CDR, bags, and the files the package ships'),
    ('apps', ('apps', 'tools'), 'headless runs, studies, reports, debriefs, plots; build tools'),
    ('station', ('station',), "the web station's server, page and command checks (ROS-free)"),
    ('nodes', ('nodes', 'cli'), 'the ROS nodes and the rescue-sim command'),
)
PACKAGE = 'rescue_sim'
ROOT = Path(__file__).resolve().parents[1]


@dataclass(frozen=True)
class Arrow:
    """One import: ``source`` imports ``target`` (at ``line``; ``inner``: in a function)."""

    source: str
    target: str
    line: int
    inner: bool


def layer_of(module: str) -> int:
    """Return the rank of a module's layer in :data:`LAYERS` (-1 for the package's own root)."""
    parts = module.split('.')
    if len(parts) < 2:
        return -1
    for rank, (_, folders, _) in enumerate(LAYERS):
        if parts[1] in folders:
            return rank
    raise ValueError(f'{module}: in no layer (add its folder to LAYERS)')


def modules(root: Path = ROOT) -> dict[str, Path]:
    """Return {module name: file} of every module of the package."""
    found = {}
    for path in sorted(root.rglob('*.py')):
        rel = path.relative_to(root.parent).with_suffix('')
        parts = list(rel.parts)
        if parts[-1] == '__init__':
            parts = parts[:-1]
        found['.'.join(parts)] = path
    return found


def _resolve(known: dict, package: str, level: int, name: str | None, alias: str) -> str | None:
    """Return the module an ``from ... import alias`` names (a submodule where one is)."""
    if level:
        base = package.split('.')[:len(package.split('.')) - (level - 1)]
        target = '.'.join(base + ([name] if name else []))
    else:
        target = name or ''
    if not target.startswith(PACKAGE):
        return None
    sub = f'{target}.{alias}'
    return sub if sub in known else (target if target in known else None)


def import_graph(root: Path = ROOT) -> list[Arrow]:
    """Return every import of one module of the package by another (module doc)."""
    known = modules(root)
    arrows = []
    for module, path in known.items():
        package = module if path.name == '__init__.py' else module.rsplit('.', 1)[0]
        tree = ast.parse(path.read_text(), str(path))
        inner_lines = {n.lineno for f in ast.walk(tree)
                       if isinstance(f, (ast.FunctionDef, ast.AsyncFunctionDef))
                       for n in ast.walk(f) if isinstance(n, (ast.Import, ast.ImportFrom))}
        for node in ast.walk(tree):
            targets = []
            if isinstance(node, ast.Import):
                targets = [a.name for a in node.names if a.name.startswith(PACKAGE)]
                targets = [t if t in known else t.rsplit('.', 1)[0] for t in targets]
            elif isinstance(node, ast.ImportFrom):
                targets = [_resolve(known, package, node.level, node.module, a.name)
                           for a in node.names]
            for target in targets:
                if target and target != module:
                    arrows.append(Arrow(module, target, node.lineno,
                                        node.lineno in inner_lines))
    return arrows


def cycles(arrows: list[Arrow]) -> list[list[str]]:
    """Return the strongly connected groups of two or more modules (Tarjan's algorithm)."""
    graph: dict[str, set[str]] = {}
    for a in arrows:
        graph.setdefault(a.source, set()).add(a.target)
        graph.setdefault(a.target, set())
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on: set[str] = set()
    groups = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            group = []
            while True:
                w = stack.pop()
                on.discard(w)
                group.append(w)
                if w == v:
                    break
            if len(group) > 1:
                groups.append(sorted(group))

    limit = sys.getrecursionlimit()
    sys.setrecursionlimit(max(limit, 10 * len(graph) + 100))
    try:
        for v in sorted(graph):
            if v not in index:
                visit(v)
    finally:
        sys.setrecursionlimit(limit)
    return groups


def violations(arrows: list[Arrow]) -> list[str]:
    """Return one line for each arrow that points up a layer and for each cycle."""
    out = []
    for a in arrows:
        src, dst = layer_of(a.source), layer_of(a.target)
        if dst > src:
            where = 'inside a function' if a.inner else 'at module level'
            out.append(f'{a.source}:{a.line} imports {a.target} {where}: layer '
                       f'{LAYERS[src][0]} points up to {LAYERS[dst][0]}')
    for group in cycles(arrows):
        out.append(f'cycle of {len(group)} modules: {", ".join(group)}')
    return out


def layer_arrows(arrows: list[Arrow]) -> Counter:
    """Return {(source layer, target layer): count of module arrows} between layers."""
    return Counter((LAYERS[layer_of(a.source)][0], LAYERS[layer_of(a.target)][0])
                   for a in arrows if layer_of(a.source) >= 0 and layer_of(a.target) >= 0)


def summary(arrows: list[Arrow]) -> str:
    """Return the layers with their modules and the arrows between layers, as text."""
    known = {a.source for a in arrows} | {a.target for a in arrows}
    per_layer = Counter(LAYERS[layer_of(m)][0] for m in known if layer_of(m) >= 0)
    lines = [f'{len(arrows)} imports between {len(known)} modules; '
             f'{len(violations(arrows))} violations']
    for rank, (name, folders, what) in enumerate(LAYERS):
        lines.append(f'{rank} {name:8s} {"/, ".join(folders)}/ ({per_layer[name]} modules): '
                     f'{what}')
    for (src, dst), n in sorted(layer_arrows(arrows).items()):
        if src != dst:
            lines.append(f'  {src} -> {dst}: {n}')
    return '\n'.join(lines)


def draw(arrows: list[Arrow], path: Path) -> None:
    """Draw the layers as boxes, lowest at the bottom, and the arrows between them (PNG)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    counts = layer_arrows(arrows)
    known = {a.source for a in arrows} | {a.target for a in arrows}
    fig, ax = plt.subplots(figsize=(11, 7))
    ys = {name: rank * 1.6 for rank, (name, _, _) in enumerate(LAYERS)}
    for rank, (name, folders, what) in enumerate(LAYERS):
        n = sum(1 for m in known if layer_of(m) == rank)
        ax.add_patch(plt.Rectangle((0, ys[name] - 0.45), 6, 0.9, fc='#dde8f4', ec='#2c5d8f'))
        ax.text(0.15, ys[name] + 0.12, f'{name}  ({", ".join(f + "/" for f in folders)}, '
                f'{n} modules)', fontsize=11, weight='bold', va='center')
        ax.text(0.15, ys[name] - 0.22, what, fontsize=9, va='center')
    rank = {name: r for r, (name, _, _) in enumerate(LAYERS)}
    pairs = sorted(((src, dst, n) for (src, dst), n in counts.items() if src != dst),
                   key=lambda x: (-rank[x[0]], -rank[x[1]]))
    for i, (src, dst, n) in enumerate(pairs):
        up = rank[src] < rank[dst]            # (an arrow up is a violation: drawn red)
        x = 6.4 + 0.32 * i
        y0 = ys[src] + (0.45 if up else -0.45)
        y1 = ys[dst] + (-0.45 if up else 0.45)
        ax.annotate('', xy=(x, y1), xytext=(x, y0),
                    arrowprops={'arrowstyle': '->', 'color': 'red' if up else '#2c5d8f'})
        ax.plot([6.0, x], [y0, y0], color='#bbbbbb', lw=0.6)
        ax.text(x + 0.03, y1 + (0.08 if not up else -0.3), str(n), fontsize=7)
    ax.set_xlim(-0.2, 6.4 + 0.32 * len(pairs) + 0.3)
    ax.set_ylim(-0.8, ys[LAYERS[-1][0]] + 0.8)
    ax.axis('off')
    ax.set_title('rescue_sim layers, from the imports (arrow: imports; number: module imports)',
                 fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    """Print the summary and violations; ``--write DIR`` draws DIR/architecture.png too."""
    args = sys.argv[1:] if argv is None else argv
    arrows = import_graph()
    print(summary(arrows))
    for line in violations(arrows):
        print('  ' + line)
    if args[:1] == ['--write']:
        folder = Path(args[1]) if len(args) > 1 else Path('docs')
        draw(arrows, folder / 'architecture.png')
        print(f'wrote {folder / "architecture.png"}')
    return 1 if violations(arrows) else 0


if __name__ == '__main__':
    sys.exit(main())
