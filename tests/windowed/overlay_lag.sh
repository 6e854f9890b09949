#!/usr/bin/env bash
# Windowed check: how late the overlay follows a 2D drag in the real editor,
# and how much of that is the plugin's own work. The coin's drag as
# drag_2d.sh performs it, with the plugin timed apart from the renderer
# (lag_probe.gd). Per editor frame of each drag: the frame time, the plugin's
# own time in its 2D input and draw callbacks and its _process; per XTest
# motion: from when it was sent to when the renderer was done with the first
# frame that drew the overlay after the editor handled that motion. The
# figures go to build/screenshots/lag_figures.json; the check fails when the
# plugin's own time takes more than a tenth of the drag's time, or one frame
# of the drag more than LAG_PLUGIN_MS (50 ms; the release's frame, which
# commits the take, is reported apart), or a tenth of the motions never show.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"
windowed_drag lag
python3 - "$REPO/build/screenshots" "${LAG_PLUGIN_MS:-50}" $WINDOWED_PAUSES <<'PY'
import json, os, sys

out, plugin_ms, pauses = sys.argv[1], float(sys.argv[2]), sys.argv[3:]
lag = json.load(open(os.path.join(out, "lag_lag.json")))
offset = lag["wall_minus_ticks"]


def wall(ticks):
    return ticks / 1e6 + offset


def pct(values, p):
    values = sorted(values)
    return values[min(len(values) - 1, int(round(p / 100.0 * (len(values) - 1))))]


frames = {f[0]: (f[1], f[2]) for f in lag["frames"]}
ids = sorted(frames)
own = {}
for kind in ("events", "draws", "processes"):
    for row in lag[kind]:
        begun, ended = (row[4], row[5]) if kind == "events" else (row[1], row[2])
        own.setdefault(row[0], {"input": 0, "draw": 0, "process": 0})
        own[row[0]][{"events": "input", "draws": "draw", "processes": "process"}[kind]] += ended - begun
presses = [e for e in lag["events"] if e[1] == "press"]
releases = [e for e in lag["events"] if e[1] == "release"]
figures = []
failed = []
for n, pause in enumerate(pauses, start=1):
    log = json.load(open(os.path.join(out, "lag_moves.json" if n == 1 else "lag_%d_moves.json" % n)))
    press, release = presses[n - 1], releases[n - 1]
    drag_ids = [i for i in ids if press[0] <= i <= release[0]]
    motions = [e for e in lag["events"] if e[1] == "motion" and press[4] <= e[4] <= release[4]]
    # The frames of the motion (those of the rest after the press draw
    # nothing new and take a few milliseconds).
    moving_ids = [i for i in drag_ids if i >= motions[0][0]]
    frame_ms = [(frames[b][0] - frames[a][0]) / 1000.0 for a, b in zip(moving_ids, moving_ids[1:])]
    # The release's frame commits the take (the retime, its undo step, the
    # review): no part of the overlay's lag, so apart.
    release_ms = sum(own.get(release[0], {}).values()) / 1000.0
    moving = [i for i in moving_ids if i != release[0]]
    press_ms = sum(own.get(press[0], {}).values()) / 1000.0
    plugin = [sum(own.get(i, {}).values()) / 1000.0 for i in moving]
    inputs = [own.get(i, {}).get("input", 0) / 1000.0 for i in moving]
    draws = [own.get(i, {}).get("draw", 0) / 1000.0 for i in moving]
    # Each motion sent, matched in order to the editor's motion event at its
    # point, and to the first overlay drawn after that event was handled.
    draws_after = sorted(d for d in lag["draws"] if press[4] <= d[1])
    latency, start_latency, waited, at = [], [], [], 0
    unmatched = 0
    set_off = log["press"] + log["pause"]
    for x, y, _planned, sent in log["moves"]:
        j = at
        while j < len(motions) and (abs(motions[j][2] - x) > 0.5 or abs(motions[j][3] - y) > 0.5):
            j += 1
        if j == len(motions):
            unmatched += 1
            continue
        at = j + 1
        drawn = next((d for d in draws_after if d[1] >= motions[j][5]), None)
        if drawn is None or frames.get(drawn[0], (-1, -1))[1] < 0:
            unmatched += 1
            continue
        shown = wall(frames[drawn[0]][1])
        latency.append((shown - sent) * 1000.0)
        waited.append((wall(motions[j][4]) - sent) * 1000.0)
        if sent - set_off <= 0.5:
            start_latency.append((shown - sent) * 1000.0)
    total_frame = (frames[drag_ids[-1]][0] - frames[drag_ids[0]][0]) / 1000.0
    # Every frame from the press to the release's but the release's own.
    spent = sum(sum(own.get(i, {}).values()) for i in drag_ids[:-1]) / 1000.0
    share = spent / total_frame if total_frame > 0 else 0.0
    f = {
        "pause": float(pause),
        "frames": len(drag_ids),
        "moving_frames": len(moving_ids),
        "frame_ms": {"median": pct(frame_ms, 50), "p90": pct(frame_ms, 90), "max": max(frame_ms)},
        "plugin_ms": {"median": pct(plugin, 50), "p90": pct(plugin, 90), "max": max(plugin)},
        "press_frame_plugin_ms": press_ms,
        "release_frame_plugin_ms": release_ms,
        "input_ms_max": max(inputs),
        "draw_ms_max": max(draws),
        "plugin_share": share,
        "motions": len(log["moves"]),
        "unmatched": unmatched,
        "latency_ms": {"median": pct(latency, 50), "p90": pct(latency, 90), "max": max(latency)},
        "until_handled_ms": {"median": pct(waited, 50), "max": max(waited)},
        "first_half_second_latency_ms_max": max(start_latency) if start_latency else None,
    }
    figures.append(f)
    print("pause %s s: %d frames from the press to the release, %d of them moving; frame %.0f ms median, %.0f p90, %.0f max; "
          "the plugin's own %.1f ms median, %.1f p90, %.1f max a frame (the press's %.1f; input %.1f, draw %.1f "
          "at most), %.1f %% of the drag's time (the release's commit %.0f ms); motion to overlay shown %.0f ms "
          "median, %.0f p90, %.0f max (%.0f max in the first 0.5 s), of which until the editor handled it "
          "%.0f median, %.0f max; %d of %d motions matched"
          % (pause, f["frames"], f["moving_frames"], f["frame_ms"]["median"], f["frame_ms"]["p90"], f["frame_ms"]["max"],
             f["plugin_ms"]["median"], f["plugin_ms"]["p90"], f["plugin_ms"]["max"], f["press_frame_plugin_ms"],
             f["input_ms_max"], f["draw_ms_max"], 100.0 * share, release_ms, f["latency_ms"]["median"],
             f["latency_ms"]["p90"], f["latency_ms"]["max"], f["first_half_second_latency_ms_max"] or 0.0,
             f["until_handled_ms"]["median"], f["until_handled_ms"]["max"],
             len(log["moves"]) - unmatched, len(log["moves"])))
    if share > 0.1:
        failed.append("pause %s s: the plugin took %.1f %% of the drag's frame time" % (pause, 100.0 * share))
    if max(f["plugin_ms"]["max"], press_ms) > plugin_ms:
        failed.append("pause %s s: the plugin took %.1f ms in one frame" % (pause, max(f["plugin_ms"]["max"], press_ms)))
    if unmatched > len(log["moves"]) / 10:
        failed.append("pause %s s: %d of %d motions never showed" % (pause, unmatched, len(log["moves"])))
json.dump(figures, open(os.path.join(out, "lag_figures.json"), "w"), indent=1)
assert not failed, "; ".join(failed)
PY
