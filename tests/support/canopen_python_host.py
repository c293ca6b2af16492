#!/usr/bin/python3
"""An independent CANopen host for bench_can_test: Debian's python-can on the slcan line.

    canopen_python_host.py CHANNEL NODE

Opens CHANNEL (socket://HOST:PORT or a serial path) with python-can's slcan interface,
sends NMT reset communication to NODE, waits for its boot-up, reads its device type
(0x1000) by expedited SDO and prints "boot-up" and "device type 0x%08X". Exits 3 when
an answer does not come within 2 s.
"""
import struct
import sys
import time

import can


def wait_for(bus, arbitration_id, deadline):
    while time.monotonic() < deadline:
        message = bus.recv(timeout=0.05)
        if message is not None and message.arbitration_id == arbitration_id:
            return message
    return None


def main():
    channel, node = sys.argv[1], int(sys.argv[2])
    bus = can.Bus(interface="slcan", channel=channel, bitrate=500000, sleep_after_open=0)
    try:
        bus.send(can.Message(arbitration_id=0x000, is_extended_id=False, data=bytes([0x82, node])))
        boot = wait_for(bus, 0x700 + node, time.monotonic() + 2.0)
        if boot is None or bytes(boot.data) != b"\x00":
            return 3
        print("boot-up", flush=True)
        bus.send(can.Message(arbitration_id=0x600 + node, is_extended_id=False,
                             data=bytes([0x40, 0x00, 0x10, 0x00, 0, 0, 0, 0])))
        reply = wait_for(bus, 0x580 + node, time.monotonic() + 2.0)
        if reply is None or reply.data[0] != 0x43:
            return 3
        print("device type 0x%08X" % struct.unpack("<I", bytes(reply.data[4:8]))[0], flush=True)
        return 0
    finally:
        bus.shutdown()


if __name__ == "__main__":
    sys.exit(main())
