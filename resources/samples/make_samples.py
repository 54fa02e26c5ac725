#!/usr/bin/env python3
"""Makes the sample streams in this folder (run once; the results are committed).

It writes JSON lines (message types and fields only; header bytes come from
the protocol library through `ronny encode`), encodes them, then adds a few
corrupt bytes as a noisy Bluetooth link would.

    python3 make_samples.py PATH/TO/ronny
"""
import json
import random
import subprocess
import sys

SQUARE_MM = 400
TICK_MS = 50


def drive_north(dialect, seconds, rng):
    """A robot driving north from the start square (16, 16) along a corridor."""
    lines = [{"type": "autonomous_mode"}]
    x, y = 16, 16
    travelled = 0
    pending = 0  # the 2015 comm unit accumulates distance up to 100 mm
    for tick in range(seconds * 1000 // TICK_MS):
        step = rng.randint(8, 12)  # about 0.2 m/s
        travelled += step
        if dialect == "2015":
            pending += step
            if pending >= 100:
                lines.append({"type": "odometry", "distance_mm": 100})
                pending -= 100
        else:
            lines.append({"type": "odometry", "distance_mm": step,
                          "rotation_deg": rng.choice([0, 0, 0, 1, -1])})
        # Sensor values: 5 Hz relay (0xb0) in the standard dialect; the 2015
        # comm unit relayed every sixth 25 Hz reading under 0x40.
        every = 4 if dialect == "standard" else 5
        if tick % every == 0:
            front = SQUARE_MM * 3 - travelled % (SQUARE_MM * 3)
            reading = {
                "left_rear": 140 + rng.randint(-5, 5),
                "left_front": 140 + rng.randint(-5, 5),
                "right_front": 138 + rng.randint(-5, 5),
                "right_rear": 138 + rng.randint(-5, 5),
                "front": front if 148 <= front <= 891 else (0 if front < 148 else 65535),
            }
            kind = "sensor_relay" if dialect == "standard" else "sensor_readings"
            lines.append(dict({"type": kind}, **reading))
        if travelled >= SQUARE_MM:
            travelled -= SQUARE_MM
            x -= 1
            lines.append({"type": "position", "x": x, "y": y})
            lines.append({"type": "mapped_square", "x": x, "y": y})
            lines.append({"type": "mapped_wall", "x": x, "y": y - 1})
            lines.append({"type": "mapped_wall", "x": x, "y": y + 1})
        if dialect == "2015" and tick == 77:
            # The comm unit saw 0xd1 (play sound) on the bus and did not know it.
            lines.append({"type": "comm_error_report", "bus_header": "0xd1"})
    lines.append({"type": "tape_found"})
    lines.append({"type": "mapped_goal", "x": x, "y": y})
    lines.append({"type": "manual_mode"})
    return lines


def encode(ronny, dialect, lines):
    text = "".join(json.dumps(line) + "\n" for line in lines)
    args = [ronny, "encode", "--dialect", dialect, "-"]
    return bytearray(subprocess.run(args, input=text.encode(), stdout=subprocess.PIPE,
                                    check=True).stdout)


def corrupt(stream, rng):
    """One overwritten byte, one inserted byte, one lost byte (in that order
    of position), all in the first 80% so the stream ends cleanly."""
    places = sorted(rng.sample(range(10, len(stream) * 8 // 10), 3), reverse=True)
    del stream[places[0]]               # a lost byte
    stream.insert(places[1], 0x00)      # a spurious byte
    stream[places[2]] = 0xFF            # a garbled byte
    return stream


def main():
    ronny = sys.argv[1]
    for dialect, name, seed in (("standard", "robot-to-pc.bin", 1),
                                ("2015", "robot-to-pc-2015.bin", 2)):
        rng = random.Random(seed)
        stream = corrupt(encode(ronny, dialect, drive_north(dialect, 12, rng)), rng)
        with open(name, "wb") as out:
            out.write(stream)


if __name__ == "__main__":
    main()
