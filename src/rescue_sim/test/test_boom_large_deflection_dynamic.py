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
The whole launch model, a boat hanging from the tip of a flexible boom, against the elastica.

Large-deflection cantilever with self-weight w and a dead tip load P (Bernoulli-Euler,
inextensible), s the arc length from the clamped root, theta the slope below horizontal:

    EI theta'' = -(P + w (L - s)) cos(theta),  theta(0) = 0,  theta'(L) = 0,
    tip drop = integral of sin(theta) ds

solved by scipy's solve_bvp (reference_models.elastica_with_self_weight), independently of
the model's lumped-mass chain. The model is stepped by its default (multirate) scheme for a
few seconds from its static start; its tip must stay within 1 % of the elastica's drop for
W = P L^2 / EI from 0.1 to 10 (the paper's own comparison is with Bisshopp and Drucker's
tip-load elastica, which the solver reproduces without self-weight).
"""
import numpy as np
import pytest
from rescue_sim.model import Simulation
from rescue_sim.model.reference_models import (bisshopp_drucker, elastica_with_self_weight,
                                               hanging_cantilever)

LENGTH = 5.0
NODES = 30


def tip_errors(w: float) -> dict:
    """Run the hanging launch for 3 s; return the tip's drop and reach against the elastica."""
    sc = hanging_cantilever(w, LENGTH, NODES)
    sim = Simulation(sc)
    sysm = sim.system
    boom = sysm.boom
    # Loads of the elastica: the boat's weight and the lumped wire at the tip, the boom's own
    # weight along it (the model lumps half a segment at the tip: the same total).
    wire = (boom.mass[-1] - boom.mu * boom.l0 / 2) * sysm.g
    p = sysm.mass * sysm.g + wire
    drop_ref, reach_ref = elastica_with_self_weight(p * LENGTH ** 2 / boom.ei,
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


@pytest.mark.parametrize('w', [1.0, 10.0])
def test_the_elastica_solver_reproduces_bisshopp_drucker(w):
    _, drop, reach = bisshopp_drucker(w)
    d, x = elastica_with_self_weight(w, 0.0)
    assert d == pytest.approx(drop, abs=5e-5) and x == pytest.approx(reach, abs=5e-5)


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
