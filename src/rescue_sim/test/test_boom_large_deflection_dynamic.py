"""
The whole launch model, a boat hanging from the tip of a flexible boom, against the elastica.

Large-deflection cantilever with self-weight w and a dead tip load P (Bernoulli-Euler,
inextensible), s the arc length from the clamped root, theta the slope below horizontal:

    EI theta'' = -(P + w (L - s)) cos(theta),  theta(0) = 0,  theta'(L) = 0,
    tip drop = integral of sin(theta) ds

solved here by scipy's solve_bvp (continuation in the load), independently of the model's
lumped-mass chain. The model is stepped by its default (multirate) scheme for a few seconds
from its static start; its tip must stay within 1 % of the elastica's drop for W = P L^2 / EI
from 0.1 to 10 (the paper's own comparison is with Bisshopp and Drucker's tip-load elastica).
"""
import numpy as np
import pytest
from rescue_sim.model import scenario_from_dict, Simulation
from scipy.integrate import solve_bvp

LENGTH = 5.0
NODES = 30


def elastica_tip(w_tip: float, w_self: float) -> tuple[float, float]:
    """Return (drop, reach) / L of the cantilever: W = P L^2 / EI, Ws = w L^3 / EI."""
    s = np.linspace(0.0, 1.0, 201)
    y = np.zeros((3, s.size))              # theta, theta', drop
    sol = None
    for lam in np.linspace(0.0, 1.0, 21)[1:]:
        a, b = lam * w_tip, lam * w_self

        def rhs(s, y, a=a, b=b):
            return np.vstack([y[1], -(a + b * (1 - s)) * np.cos(y[0]), np.sin(y[0])])

        def bc(ya, yb):
            return np.array([ya[0], yb[1], ya[2]])

        sol = solve_bvp(rhs, bc, s, y, tol=1e-9, max_nodes=100000)
        assert sol.success, sol.message
        s, y = sol.x, sol.y
    reach = np.trapezoid(np.cos(sol.sol(np.linspace(0, 1, 4001))[0]),
                         np.linspace(0, 1, 4001))
    return float(sol.y[2, -1]), float(reach)


def _scenario(w: float):
    """Horizontal boom of LENGTH with I set so that the boat's weight gives W = P L^2 / EI."""
    base = {'sea': {'spectrum': 'calm'}, 'ship': {'motion': 'fixed'},
            'winch': {'mode': 'hold'}, 'contact': {'enabled': False}, 'duration': 5.0,
            'boom': {'length': LENGTH, 'elevation': 0.0, 'nodes': NODES, 'area': 4.0e-3,
                     'damping_ratio': 0.05},
            'initial': {'distance_boat_widths': None, 'height_above_water': 0.5}}
    sc = scenario_from_dict(base)
    weight = sc.boat.mass * 9.80665
    base['boom']['second_moment'] = weight * LENGTH ** 2 / (w * sc.boom.youngs_modulus)
    return scenario_from_dict(base)


def tip_errors(w: float) -> dict:
    """Run the hanging launch for 3 s; return the tip's drop and reach against the elastica."""
    sc = _scenario(w)
    sim = Simulation(sc)
    sysm = sim.system
    boom = sysm.boom
    # Loads of the elastica: the boat's weight and the lumped wire at the tip, the boom's own
    # weight along it (the model lumps half a segment at the tip: the same total).
    wire = (boom.mass[-1] - boom.mu * boom.l0 / 2) * sysm.g
    p = sysm.mass * sysm.g + wire
    drop_ref, reach_ref = elastica_tip(p * LENGTH ** 2 / boom.ei,
                                       boom.mu * sysm.g * LENGTH ** 3 / boom.ei)
    root = sim.output().boom_nodes[0]
    tips, tension = [], []
    for _ in range(int(3.0 * sc.output_rate)):
        out = sim.advance()
        tips.append(out.boom_nodes[-1] - root)
        tension.append(out.tension)
    tips = np.array(tips)
    drop = -tips[:, 2] / LENGTH
    reach = sc.outboard() * tips[:, 1] / LENGTH
    return {'W': p * LENGTH ** 2 / boom.ei, 'drop_ref': drop_ref, 'reach_ref': reach_ref,
            'drop_err': float(np.max(np.abs(drop - drop_ref)) / drop_ref),
            'reach_err': float(np.max(np.abs(reach - reach_ref)) / reach_ref),
            'tension_err': float(np.max(np.abs(np.array(tension) - sysm.mass * sysm.g))
                                 / (sysm.mass * sysm.g)),
            'phase': sim.phase}


@pytest.mark.parametrize('w', [0.1, 1.0, 2.0, 5.0, 10.0])
def test_hanging_boat_settles_on_the_elastica(w):
    r = tip_errors(w)
    assert r['phase'] == 'hanging'
    assert r['drop_err'] < 0.01, r
    assert r['reach_err'] < 0.01, r
    assert r['tension_err'] < 1e-3, r          # at rest: the boat hangs still under the tip


if __name__ == '__main__':
    for w in (0.1, 1.0, 2.0, 5.0, 10.0):
        r = tip_errors(w)
        print(f"W {w:5.1f}: drop/L {r['drop_ref']:.4f} (error {100 * r['drop_err']:.3f} %), "
              f"reach/L {r['reach_ref']:.4f} (error {100 * r['reach_err']:.3f} %)")
