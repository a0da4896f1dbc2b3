"""``rescue-sim``: command-line entry to the simulator (headless runs, nodes, checks)."""
from __future__ import annotations

import argparse
from pathlib import Path
import sys


def _default_scenario() -> Path:
    try:
        from ament_index_python.packages import get_package_share_directory
        p = Path(get_package_share_directory('rescue_sim')) / 'config' / 'default.yaml'
        if p.exists():
            return p
    except Exception:  # noqa: BLE001 - not installed: use the source tree
        pass
    return Path(__file__).resolve().parents[2] / 'config' / 'default.yaml'


def _load(path: str):
    from ..model import load_scenario, ScenarioError
    try:
        return load_scenario(path)
    except ScenarioError as exc:
        print(f'rescue-sim: {path}: {exc}', file=sys.stderr)
        raise SystemExit(2) from None
    except OSError as exc:
        print(f'rescue-sim: {path}: {exc.strerror}', file=sys.stderr)
        raise SystemExit(2) from None


def cmd_check(args) -> int:
    sc = _load(args.scenario)
    h, t = sc.sea_height_period()
    print(f'{args.scenario}: ok ({sc.sea.spectrum}, H {h:.2f} m, T {t:.2f} s, boom '
          f'{sc.boom_length():.2f} m, gap {sc.initial_gap():.2f} m)')
    return 0


def cmd_run(args) -> int:
    from ..runner import run_headless
    sc = _load(args.scenario)
    bar = None
    if args.progress:
        from tqdm import tqdm
        total = args.duration if args.duration is not None else sc.duration
        bar = tqdm(total=round(total, 3), unit='sim s', file=sys.stderr)
        last = [0.0]

        def progress(out):
            bar.update(round(out.time - last[0], 6))
            last[0] = out.time
    summary = run_headless(sc, bag=args.bag, duration=args.duration, storage=args.storage,
                           name=str(args.scenario), progress=progress if bar else None)
    if bar:
        bar.close()
    print(summary.text())
    if args.bag:
        print(f'bag           {args.bag}')
    return 1 if summary.fault else 0


def cmd_node(args) -> int:
    import importlib
    modules = {'physics': 'physics_node', 'wave': 'wave_node', 'winch': 'winch_node',
               'bringup': 'bringup', 'recorder': 'recorder_node'}
    mod = importlib.import_module(f'rescue_sim.nodes.{modules[args.name]}')
    return mod.main([sys.argv[0]] + args.ros_args) or 0


def cmd_launch(args) -> int:
    from .launch import run_launch
    _load(args.scenario)
    return run_launch(str(Path(args.scenario).resolve()), args.bag, args.real_time_factor,
                      args.after, args.timeout)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog='rescue-sim', description=__doc__,
                                formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    sub = p.add_subparsers(dest='command', required=True)
    c = sub.add_parser('check', help='validate a scenario file')
    c.add_argument('scenario')
    c.set_defaults(func=cmd_check)
    r = sub.add_parser('run', help='run a scenario headless and record a bag',
                       formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    r.add_argument('scenario', nargs='?', default=str(_default_scenario()))
    r.add_argument('--bag', help='bag directory to write (must not exist)')
    r.add_argument('--duration', type=float, help='simulated seconds (default: scenario)')
    r.add_argument('--storage', choices=['mcap', 'sqlite3'], default='mcap')
    r.add_argument('--progress', action='store_true', help='show a progress bar')
    r.set_defaults(func=cmd_run)
    la = sub.add_parser('launch', help='run the nodes over DDS and lower the boat (make run)',
                        formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    la.add_argument('scenario', nargs='?', default=str(_default_scenario()))
    la.add_argument('--bag', help='bag directory (default bags/launch_<time>)')
    la.add_argument('--real-time-factor', type=float, default=1.0)
    la.add_argument('--after', type=float, default=5.0,
                    help='simulated seconds to keep running after the result')
    la.add_argument('--timeout', type=float, default=300.0, help='wall seconds for the result')
    la.set_defaults(func=cmd_launch)
    n = sub.add_parser('node', help='run a node, like `ros2 run rescue_sim NAME`')
    n.add_argument('name', choices=['physics', 'wave', 'winch', 'bringup', 'recorder'])
    n.add_argument('ros_args', nargs=argparse.REMAINDER)
    n.set_defaults(func=cmd_node)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(sys.argv[1:] if argv is None else argv)
    return args.func(args)


if __name__ == '__main__':
    sys.exit(main())
