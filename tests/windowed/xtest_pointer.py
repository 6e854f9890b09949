#!/usr/bin/python3
"""Performs a windowed check's plan with the pointer at an exact wall-clock pace.

One process drives the X server through XTest (Debian's python3-xlib): it
moves to the first point, presses the left button, rests PAUSE seconds (an
animator's reaction after the press), then makes each move at its planned
time (STEP seconds apart, measured from the end of the pause) and releases.
The plan is performed as planned: its points are whole pixels already, and a
point the pointer is already at sends nothing, as a hand creeping within a
pixel does not. A chain of xdotool commands drifts by its per-command
overhead; this does not: it sleeps until each move's time and reports how
late the moves were.

usage: xtest_pointer.py PLAN.json SCREENSHOT.png [--pause S] [--step S] [--log MOVES.json]
The screenshot of the display is grabbed a third of the way in by a child
process (grab_screen.py), which writes it only after the moves. --log writes when each move was sent
(wall clock, seconds), for reading a run's timing afterwards.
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


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("plan")
    parser.add_argument("screenshot")
    parser.add_argument("--pause", type=float, default=0.3)
    parser.add_argument("--step", type=float, default=0.01)
    parser.add_argument("--log", default="")
    args = parser.parse_args()
    points = json.load(open(args.plan))["points"]
    if not points:
        print("the plan has no points", file=sys.stderr)
        return 1
    d = display.Display(os.environ["DISPLAY"])
    # Wall clock minus the clock the moves are timed by, to log wall times.
    offset = time.time() - time.perf_counter()
    sent = []

    def move(x, y):
        xtest.fake_input(d, X.MotionNotify, x=int(x), y=int(y))
        # Sent now, not waited for: a busy server must not hold up the clock.
        d.flush()

    move(*points[0])
    time.sleep(0.3)
    # Started now and sleeping, so no process starts while the moves run;
    # it grabs a third of the way in and writes the picture after the moves.
    shot_delay = args.pause + len(points) * args.step / 3.0
    shot_written = args.pause + len(points) * args.step + 0.5
    shooter = subprocess.Popen(
        [
            sys.executable,
            os.path.join(os.path.dirname(os.path.abspath(__file__)), "grab_screen.py"),
            args.screenshot,
            "%.3f" % (shot_delay + 0.3),
            "%.3f" % (shot_written + 0.3),
        ]
    )
    xtest.fake_input(d, X.ButtonPress, 1)
    d.sync()
    pressed = time.perf_counter()
    start = pressed + args.pause
    worst = 0.0
    for i, (x, y) in enumerate(points[1:], start=1):
        planned = start + i * args.step
        wait_until(planned)
        move(x, y)
        now = time.perf_counter()
        sent.append([x, y, planned + offset, now + offset])
        worst = max(worst, now - planned)
    performed = time.perf_counter() - start
    xtest.fake_input(d, X.ButtonRelease, 1)
    d.sync()
    released = time.perf_counter()
    shooter.wait()
    if args.log:
        with open(args.log, "w") as f:
            json.dump(
                {
                    "pause": args.pause,
                    "step": args.step,
                    "press": pressed + offset,
                    "release": released + offset,
                    "moves": sent,
                },
                f,
            )
    print(
        "performed %d moves in %.3f s after a %.2f s pause (plan %.3f s; latest move %.1f ms late)"
        % (len(points) - 1, performed, args.pause, (len(points) - 1) * args.step, worst * 1000)
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
