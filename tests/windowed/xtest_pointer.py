#!/usr/bin/python3
"""Performs a windowed check's plan with the pointer at an exact wall-clock pace.

One process drives the X server through XTest (Debian's python3-xlib): it
moves to the first point, presses the left button, rests PAUSE seconds (an
animator's reaction after the press), then makes each move at its planned
time (STEP seconds apart, measured from the end of the pause) and releases.
A chain of xdotool commands drifts by its per-command overhead; this does not:
it sleeps until each move's time and reports how late the moves were.

usage: xtest_pointer.py PLAN.json SCREENSHOT.png [--pause S] [--step S]
The screenshot of the display is taken a third of the way in, by a child
process, without pausing the moves.
"""

import argparse
import json
import os
import subprocess
import sys
import time

from Xlib import X, display
from Xlib.ext import xtest


def wait_until(deadline):
    while True:
        left = deadline - time.perf_counter()
        if left <= 0:
            return
        # Sleep most of the way, then spin: sleep alone overshoots by ~1 ms.
        time.sleep(left - 0.002 if left > 0.003 else 0)


def depart_at_first_step(points):
    """The plan with the steps before its first whole-pixel move at that move."""
    first = next((i for i, p in enumerate(points) if p != points[0]), None)
    if first is None or first == 1:
        return points
    return [points[0]] + [points[first]] * (first - 1) + points[first:]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("plan")
    parser.add_argument("screenshot")
    parser.add_argument("--pause", type=float, default=0.3)
    parser.add_argument("--step", type=float, default=0.01)
    args = parser.parse_args()
    points = json.load(open(args.plan))["points"]
    if not points:
        print("the plan has no points", file=sys.stderr)
        return 1
    points = depart_at_first_step(points)
    d = display.Display(os.environ["DISPLAY"])

    def move(x, y):
        xtest.fake_input(d, X.MotionNotify, x=int(x), y=int(y))
        # Sent now, not waited for: a busy server must not hold up the clock.
        d.flush()

    move(*points[0])
    time.sleep(0.3)
    # Started now and sleeping, so no process starts while the moves run.
    shot_delay = args.pause + len(points) * args.step / 3.0
    shooter = subprocess.Popen(
        ["sh", "-c", 'sleep "$0" && exec import -window root "$1"', "%.3f" % shot_delay, args.screenshot]
    )
    xtest.fake_input(d, X.ButtonPress, 1)
    d.sync()
    start = time.perf_counter() + args.pause
    worst = 0.0
    for i, (x, y) in enumerate(points[1:], start=1):
        planned = start + i * args.step
        wait_until(planned)
        move(x, y)
        worst = max(worst, time.perf_counter() - planned)
    performed = time.perf_counter() - start
    xtest.fake_input(d, X.ButtonRelease, 1)
    d.sync()
    shooter.wait()
    print(
        "performed %d moves in %.3f s after a %.2f s pause (plan %.3f s; latest move %.1f ms late)"
        % (len(points) - 1, performed, args.pause, (len(points) - 1) * args.step, worst * 1000)
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
