#!/usr/bin/python3
"""Performs the pointer's part of tests/windowed/dock_states.sh and takes its pictures.

One process drives the X server through XTest (Debian's python3-xlib) for
every step the editor's driver (states_driver.gd) writes: WORK/step_N.json
names the picture, its crop (screen pixels x, y, w, h) and the actions:
["move", x, y], ["down"], ["up"], ["click"] (down, a short rest, up),
["wait", seconds], ["shot"] (the picture now; at the end when no action
says so; none when NAME is empty). The picture is written to OUT/NAME.png, then WORK/step_N_done.
Ends when WORK/result.json is written (touching WORK/finished) or after
TIMEOUT seconds without a step.

usage: states_pointer.py WORK OUT [--timeout S]
"""

import argparse
import os
import sys
import time

from Xlib import X, display
from Xlib.ext import xtest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from grab_screen import write_png  # noqa: E402


def grab(d, path, crop):
    x, y, w, h = crop
    root = d.screen().root
    geometry = root.get_geometry()
    x, y = max(0, x), max(0, y)
    w, h = min(w, geometry.width - x), min(h, geometry.height - y)
    image = root.get_image(x, y, w, h, X.ZPixmap, 0xFFFFFFFF)
    # 32 bits a pixel, blue green red and a byte of padding (a 24-bit TrueColor screen).
    raw = image.data
    rgb = bytearray(w * h * 3)
    rgb[0::3] = raw[2::4]
    rgb[1::3] = raw[1::4]
    rgb[2::3] = raw[0::4]
    write_png(path, w, h, bytes(rgb))


def perform(d, step, out):
    shot = os.path.join(out, step["name"] + ".png")
    taken = False
    for action in step["actions"]:
        kind = action[0]
        if kind == "move":
            xtest.fake_input(d, X.MotionNotify, x=int(action[1]), y=int(action[2]))
            d.flush()
        elif kind == "down":
            xtest.fake_input(d, X.ButtonPress, 1)
            d.sync()
        elif kind == "up":
            xtest.fake_input(d, X.ButtonRelease, 1)
            d.sync()
        elif kind == "click":
            xtest.fake_input(d, X.ButtonPress, 1)
            d.sync()
            time.sleep(0.08)
            xtest.fake_input(d, X.ButtonRelease, 1)
            d.sync()
        elif kind == "wait":
            time.sleep(float(action[1]))
        elif kind == "shot":
            grab(d, shot, step["crop"])
            taken = True
        else:
            raise ValueError("unknown action %r" % (action,))
    if not taken and step["name"]:
        # The editor redraws what changed after its frame: give it one more.
        time.sleep(0.5)
        grab(d, shot, step["crop"])
    if step["name"]:
        print("%s: %dx%d at %d,%d" % (step["name"], step["crop"][2], step["crop"][3], step["crop"][0], step["crop"][1]))


def main():
    import json

    parser = argparse.ArgumentParser()
    parser.add_argument("work")
    parser.add_argument("out")
    parser.add_argument("--timeout", type=float, default=240.0)
    args = parser.parse_args()
    d = display.Display(os.environ["DISPLAY"])
    n = 1
    waited_since = time.monotonic()
    while time.monotonic() - waited_since < args.timeout:
        path = os.path.join(args.work, "step_%d.json" % n)
        if os.path.exists(path):
            time.sleep(0.2)
            with open(path) as f:
                step = json.load(f)
            # Drawn after the driver's last change: a frame under llvmpipe
            # may take a few hundred milliseconds.
            time.sleep(1.0)
            perform(d, step, args.out)
            open(os.path.join(args.work, "step_%d_done" % n), "w").close()
            n += 1
            waited_since = time.monotonic()
        elif os.path.exists(os.path.join(args.work, "result.json")):
            open(os.path.join(args.work, "finished"), "w").close()
            return 0
        else:
            time.sleep(0.1)
    print("no step %d from the editor in %.0f s" % (n, args.timeout), file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
