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

"""No DDS traffic leaves loopback: a raw capture on every interface while the nodes talk."""
import os
import socket
import struct
import threading
import time

import pytest

from conftest import spin_until

ETH_P_ALL = 0x0003


def _rtps_packets(stop: threading.Event, seen: dict) -> None:
    s = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.htons(ETH_P_ALL))
    s.settimeout(0.2)
    try:
        while not stop.is_set():
            try:
                data, addr = s.recvfrom(65535)
            except socket.timeout:
                continue
            ifname = addr[0]
            # Loopback frames carry a 14-byte Ethernet header too (all-zero addresses).
            if len(data) < 14 + 20 + 8:
                continue
            ethertype = struct.unpack('!H', data[12:14])[0]
            if ethertype != 0x0800:
                continue
            ip = data[14:]
            ihl = (ip[0] & 0x0F) * 4
            if ip[9] != 17:                     # UDP only
                continue
            payload = ip[ihl + 8:]
            if payload[:4] == b'RTPS':
                seen[ifname] = seen.get(ifname, 0) + 1
    finally:
        s.close()


@pytest.mark.skipif(os.geteuid() != 0, reason='a raw packet capture needs root')
def test_no_rtps_packet_off_loopback(nodes, probe):
    from geometry_msgs.msg import PoseStamped
    from rclpy.qos import qos_profile_sensor_data
    seen: dict = {}
    stop = threading.Event()
    cap = threading.Thread(target=_rtps_packets, args=(stop, seen), daemon=True)
    cap.start()
    try:
        got = []
        probe.create_subscription(PoseStamped, '/boat/pose', got.append,
                                  qos_profile_sensor_data)
        nodes.start('physics', real_time_factor=2.0)
        nodes.start('wave')
        assert spin_until(probe, lambda: len(got) > 100, 60.0)
        time.sleep(2.0)
    finally:
        stop.set()
        cap.join(timeout=5)
    # The capture works (it sees the DDS traffic on lo) and sees none anywhere else.
    assert seen.get('lo', 0) > 50, seen
    assert {k: v for k, v in seen.items() if k != 'lo'} == {}
