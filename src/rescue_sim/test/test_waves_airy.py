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

"""Airy waves and spectra against their closed forms."""
import math

import numpy as np
import pytest

from rescue_sim.model import waves as w


@pytest.mark.parametrize('depth', [0.0, 5.0, 20.0, 200.0])
def test_dispersion_residual(depth):
    omega = np.linspace(0.2, 3.0, 50)
    k = w.dispersion_k(omega, depth)
    g = 9.81
    resid = g * k * (np.tanh(k * depth) if depth > 0 else 1.0) - omega ** 2
    assert np.max(np.abs(resid / omega ** 2)) < 1e-10


def test_dispersion_wavelengths():
    # T = 8 s: 99.92 m deep, 88.79 m at h = 20 m (shared/reference/physics.md section 4).
    omega = 2 * math.pi / 8.0
    assert 2 * math.pi / w.dispersion_k(omega, 0.0) == pytest.approx(99.92, abs=0.01)
    assert 2 * math.pi / w.dispersion_k(omega, 20.0) == pytest.approx(88.79, abs=0.01)


@pytest.mark.parametrize('depth', [0.0, 30.0])
def test_airy_kinematics_closed_form(depth):
    comps = w.regular(2.0, 6.2, direction=-math.pi / 2, depth=depth, phase=0.3)
    field = w.WaveField(comps, depth)
    a, om, k = 1.0, comps.omega[0], comps.k[0]
    t = 1.7
    pts = np.array([[3.0, 10.0, -2.0], [-5.0, 1.0, -0.5]])
    kin = field.kinematics(pts, t)
    theta = k * (-pts[:, 1]) - om * t + 0.3
    eta = a * np.cos(theta)
    assert np.max(np.abs(kin.eta - eta)) < 1e-10
    zs = pts[:, 2] - eta if depth == 0 else (pts[:, 2] - eta) * depth / (depth + eta)
    if depth == 0:
        fc = fs = np.exp(k * zs)
    else:
        fc = np.cosh(k * (zs + depth)) / np.sinh(k * depth)
        fs = np.sinh(k * (zs + depth)) / np.sinh(k * depth)
    u_h = a * om * fc * np.cos(theta)
    assert np.max(np.abs(kin.velocity[:, 1] - (-u_h))) < 1e-10
    assert np.max(np.abs(kin.velocity[:, 0])) < 1e-10
    assert np.max(np.abs(kin.velocity[:, 2] - a * om * fs * np.sin(theta))) < 1e-10
    assert np.max(np.abs(kin.acceleration[:, 2] + a * om ** 2 * fs * np.cos(theta))) < 1e-10


def test_surface_velocity_is_elevation_rate():
    comps = w.regular(3.0, 12.53, direction=0.4, depth=0.0)
    field = w.WaveField(comps, 0.0)
    x, y, t, h = 2.0, -7.0, 4.0, 1e-5
    deta = (field.elevation(np.array([x]), np.array([y]), t + h)
            - field.elevation(np.array([x]), np.array([y]), t - h)) / (2 * h)
    eta = field.elevation(np.array([x]), np.array([y]), t)
    kin = field.kinematics(np.array([[x, y, eta[0]]]), t)
    assert kin.velocity[0, 2] == pytest.approx(deta[0], rel=1e-6)


@pytest.mark.parametrize('spectrum', ['jonswap', 'pierson_moskowitz'])
@pytest.mark.parametrize('hs, tp', [(1.88, 8.8), (3.25, 9.7)])
def test_synthesized_sea_has_hs(spectrum, hs, tp):
    comps = w.irregular(spectrum, hs, tp, direction=0.0, depth=0.0, n=200, seed=7)
    assert 4 * math.sqrt(comps.m0()) == pytest.approx(hs, rel=0.01)


def test_elevation_record_has_hs():
    comps = w.irregular('jonswap', 1.88, 8.8, direction=0.0, depth=0.0, n=200, seed=3)
    field = w.WaveField(comps, 0.0)
    t = np.arange(0.0, 3 * 3600.0, 0.5)
    eta = np.array([field.elevation(np.zeros(1), np.zeros(1), ti)[0] for ti in t[::4]])
    assert 4 * np.std(eta) == pytest.approx(1.88, rel=0.05)


def test_same_seed_same_sea_bit_for_bit():
    a = w.irregular('jonswap', 2.0, 9.0, direction=0.1, depth=0.0, n=64, seed=11)
    b = w.irregular('jonswap', 2.0, 9.0, direction=0.1, depth=0.0, n=64, seed=11)
    c = w.irregular('jonswap', 2.0, 9.0, direction=0.1, depth=0.0, n=64, seed=12)
    assert np.array_equal(a.amplitude, b.amplitude) and np.array_equal(a.phase, b.phase)
    assert not np.array_equal(a.phase, c.phase)


def test_jonswap_gamma_one_is_pierson_moskowitz():
    om = np.linspace(0.3, 3.0, 100)
    assert np.allclose(w.jonswap(om, 2.0, 9.0, gamma=1.0), w.pierson_moskowitz(om, 2.0, 9.0))
