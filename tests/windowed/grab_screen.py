#!/usr/bin/python3
"""Grabs the X display's root window into a PNG without holding up a drag.

`import -window root` encodes the picture while the performance runs, so the
editor competes with it for the processor; this takes the raw picture at
GRAB seconds (one request to the server), waits until ENCODE seconds have
passed, and only then writes the PNG.

usage: grab_screen.py OUT.png GRAB ENCODE
"""

import os
import struct
import sys
import time
import zlib

from Xlib import X, display


def write_png(path, width, height, rgb):
    def chunk(kind, data):
        body = kind + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    rows = b"".join(b"\x00" + rgb[y * width * 3:(y + 1) * width * 3] for y in range(height))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(rows, 6)))
        f.write(chunk(b"IEND", b""))


def main():
    out, grab, encode = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
    begun = time.monotonic()
    d = display.Display(os.environ["DISPLAY"])
    root = d.screen().root
    geometry = root.get_geometry()
    time.sleep(max(0.0, grab - (time.monotonic() - begun)))
    image = root.get_image(0, 0, geometry.width, geometry.height, X.ZPixmap, 0xFFFFFFFF)
    time.sleep(max(0.0, encode - (time.monotonic() - begun)))
    # 32 bits a pixel, blue green red and a byte of padding (a 24-bit TrueColor screen).
    raw = image.data
    rgb = bytearray(geometry.width * geometry.height * 3)
    rgb[0::3] = raw[2::4]
    rgb[1::3] = raw[1::4]
    rgb[2::3] = raw[0::4]
    write_png(out, geometry.width, geometry.height, bytes(rgb))
    return 0


if __name__ == "__main__":
    sys.exit(main())
