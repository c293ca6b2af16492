#!/usr/bin/python3
"""An independent slcan peer for drivers_can_test: Debian's python-can on the other end.

    slcan_python_peer.py CHANNEL RECEIVE_COUNT

Opens CHANNEL (a serial port or pseudo-terminal path, or socket://HOST:PORT) with
python-can's slcan interface at 500 kbit/s, sends three frames (standard data, extended
data, standard remote), then prints each of the RECEIVE_COUNT frames it receives, one line
each: "id extended remote dlc data-hex". Exits 3 if they do not all come within 5 s.
"""
import sys
import time

import can


def main():
    channel, count = sys.argv[1], int(sys.argv[2])
    bus = can.Bus(interface="slcan", channel=channel, bitrate=500000, sleep_after_open=0)
    try:
        bus.send(can.Message(arbitration_id=0x123, is_extended_id=False, data=bytes([0xDE, 0xAD, 0xBE, 0xEF])))
        bus.send(can.Message(arbitration_id=0x18FF50E5, is_extended_id=True, data=bytes(range(8))))
        bus.send(can.Message(arbitration_id=0x701, is_extended_id=False, is_remote_frame=True, dlc=1))
        deadline = time.monotonic() + 5.0
        received = 0
        while received < count and time.monotonic() < deadline:
            message = bus.recv(timeout=0.1)
            if message is None:
                continue
            print("%X %d %d %d %s" % (message.arbitration_id, message.is_extended_id, message.is_remote_frame,
                                      message.dlc, bytes(message.data).hex()), flush=True)
            received += 1
        return 0 if received == count else 3
    finally:
        bus.shutdown()


if __name__ == "__main__":
    sys.exit(main())
