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
What the crew feels: seat accelerations, the 20 Hz low-pass, the dynamic response index.

- :func:`seat_accelerations`: the acceleration of points fixed in the boat (the seats) from
  its rigid-body motion, a_s = a + alpha x r + omega x (omega x r), r the seat from the CG
  (world frame), then expressed in the boat's axes, where MSC/Circ.616 (section 5.1) mounts
  its accelerometers.
- :class:`LowPass`: the 20 Hz low-pass MSC/Circ.616 (section 5.4) applies to occupant
  acceleration records (content above 20 Hz does not act on the body), here a 4th-order
  Butterworth (two second-order sections, scipy's design at the record's sample rate), run
  causally and chunk by chunk (a live record), or forward and back with zero phase over a
  whole record (:func:`zero_phase`, the debrief's).
- :func:`dynamic_response_index`: the spinal model x'' + 2 zeta w_n x' + w_n^2 x = a(t),
  w_n = 52.9 rad/s, zeta = 0.224 (MSC/Circ.616), integrated exactly for a piecewise-linear
  input (state-space, first-order hold); DRI = w_n^2 max x / g.

Not yet joined to the assessment: the limits of the index per axis are those of MSC.81(70)
part 1 section 6 as amended by MSC.274(85), whose text is not to hand (issue 39's note).
"""
from __future__ import annotations

import numpy as np
from scipy import signal

#: The spinal model's natural frequency [rad/s] and damping ratio (MSC/Circ.616).
DRI_OMEGA = 52.9
DRI_ZETA = 0.224
#: The occupant records' low-pass corner [Hz] and the Butterworth order used here.
LOWPASS_HZ = 20.0
LOWPASS_ORDER = 4
G = 9.81


def seat_accelerations(accel, alpha, omega, rot, seats) -> np.ndarray:
    """
    Return each seat's acceleration (S, 3) in the boat's axes [m/s^2].

    accel, alpha, omega (3,): the CG's acceleration, the angular acceleration and velocity,
    world frame; rot (3, 3): boat -> world; seats (S, 3): seat positions from the CG, boat
    frame. a_s = a + alpha x r + omega x (omega x r) with r = R r_b, returned as R^T a_s.
    """
    r = np.asarray(seats, dtype=float) @ np.asarray(rot).T
    a = (np.asarray(accel)[None, :] + np.cross(alpha, r)
         + np.cross(omega, np.cross(omega, r)))
    return a @ np.asarray(rot)


class LowPass:
    """The 20 Hz Butterworth low-pass, causal, over a record given in chunks (module doc)."""

    def __init__(self, fs: float, channels: int = 1, corner: float = LOWPASS_HZ,
                 order: int = LOWPASS_ORDER):
        if not corner < fs / 2:
            raise ValueError(f'fs: {fs} Hz samples cannot hold a {corner} Hz corner')
        self.sos = signal.butter(order, corner, fs=fs, output='sos')
        self.state = np.zeros((self.sos.shape[0], 2, channels))

    def __call__(self, chunk: np.ndarray) -> np.ndarray:
        """Return the filtered chunk (n, channels), the filter's state carried on."""
        out, self.state = signal.sosfilt(self.sos, np.asarray(chunk, dtype=float), axis=0,
                                         zi=self.state)
        return out


def zero_phase(record: np.ndarray, fs: float, corner: float = LOWPASS_HZ,
               order: int = LOWPASS_ORDER) -> np.ndarray:
    """Return a whole record (n, ...) low-passed forward and back (zero phase)."""
    return signal.sosfiltfilt(signal.butter(order, corner, fs=fs, output='sos'),
                              np.asarray(record, dtype=float), axis=0)


def dynamic_response_index(t: np.ndarray, a: np.ndarray, omega: float = DRI_OMEGA,
                           zeta: float = DRI_ZETA) -> float:
    """
    Return DRI = w_n^2 max |x| / g of the spinal model driven by a(t) [m/s^2] from rest.

    x'' + 2 zeta w_n x' + w_n^2 x = a(t) at the sample times t [s] (rising), the input
    linear between samples (scipy.signal.lsim, exact for it).
    """
    model = signal.lti([1.0], [1.0, 2.0 * zeta * omega, omega * omega])
    _, x, _ = signal.lsim(model, np.asarray(a, dtype=float), np.asarray(t, dtype=float),
                          interp=True)
    return float(omega * omega * np.max(np.abs(x)) / G)


__all__ = ['seat_accelerations', 'LowPass', 'zero_phase', 'dynamic_response_index',
           'DRI_OMEGA', 'DRI_ZETA', 'LOWPASS_HZ', 'LOWPASS_ORDER']
