#!/usr/bin/env bash
# Windowed check: the states an animator meets around the acting, in the real
# editor (states_driver.gd sets each up, states_pointer.py clicks and drags
# with XTest and takes the pictures, build/screenshots/*.png): the toolbar
# toggle off, then clicked on, the dock brought forward; a sketch that does
# not match, its message right under the sketch controls; a beat of the timing
# graph dragged past its neighbour, held a frame from it; Apply this timing
# to clicked, confirmed, the clip picked still picked; the ball's position
# and scale listed one by one under it, and a click unchecks the scale.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_moves.bash
source "$REPO/tests/windowed/windowed_moves.bash"

out="$REPO/build/screenshots"
display=$(free_display 90 98)
work=$(mktemp -d)
mkdir -p "$out"
start_display "$display" "$work"
# shellcheck disable=SC2064
trap "kill $XVFB_PID 2>/dev/null || true; pkill -P $$ 2>/dev/null || true; rm -rf '$work' || true" EXIT
rm -f "$REPO"/.godot/editor/ball_*-editstate-*.cfg
DISPLAY="$display" DRAGIMATION_EDITOR_TESTS=res://tests/windowed/states_driver.gd \
	DRAGIMATION_WINDOWED_DIR="$work" \
	"$GODOT" --editor --path "$REPO" --rendering-driver opengl3 --position 0,0 \
	--resolution 1600x900 >"$work/editor.log" 2>&1 &
editor=$!
DISPLAY="$display" /usr/bin/python3 "$REPO/tests/windowed/states_pointer.py" "$work" "$out" || {
	echo "the pointer's steps did not finish; the editor's log:"
	tail -n 40 "$work/editor.log"
	exit 1
}
wait "$editor" 2>/dev/null || true
cp "$work/result.json" "$out/states_result.json"
python3 - "$work/result.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t = r["toggle"]
assert not t["off"]["enabled"] and not t["off"]["dock_shown"], "before the click: %r" % t["off"]
assert t["on"] == {"enabled": True, "dock_shown": True, "pressed": True}, "after the click: %r" % t["on"]
print("a click on the toggle turned the tool on and brought the dock forward")
s = r["sketch"]
assert s["has_stroke"] and not s["matched"], "the one-hump stroke: %r" % s
assert s["is_error"] and s["line_below_row"], "the mismatch is said under the sketch's buttons: %r" % s
assert s["apply_disabled"] and not s["clear_disabled"], "Apply off, Clear on: %r" % s
print("the sketch did not match; the line under Apply sketch said: %s" % s["message"])
b = r["beat"]
assert b["committed"] == 0, "the timing was not kept: %r" % b
i, before, after, frame = b["beat"], b["before"], b["after"], b["frame"]
assert len(after) == len(before), "beats: %r -> %r" % (before, after)
assert abs(after[i] - (after[i - 1] + frame)) < 1e-4, "beat %d at %.4f, its neighbour at %.4f" % (i, after[i], after[i - 1])
assert b["labels"], "no label while the beat was dragged"
print("beat %d dragged past its neighbour: %.3f -> %.3f s, %.4f s after it (while dragged: %s)" % (
    i + 1, before[i], after[i], after[i] - after[i - 1], b["labels"][-1]))
a = r["apply_to"]
assert a["result"] == ("Applied the timing of 'bounce' to 'bounce_slow'. The timing of 'bounce' (2.000 s) "
    "was scaled to the length of 'bounce_slow' (3.000 s)."), "Apply to said: %r" % a["result"]
assert a["is_note"] and a["picked"] == "bounce_slow", "Apply to: %r" % a
assert a["result_in_view"], "the confirmation ran past the dock's bottom"
assert a["keys_after"] != a["keys_before"], "bounce_slow was not retimed"
print("Apply to said: %s (still picked: %s)" % (a["result"], a["picked"]))
k = r["tracks"]
rows = [row[:3] for row in k["rows"]]
assert ["Ball", "Ball", "position_3d"] in rows and ["Ball", "Ball", "scale_3d"] in rows, "rows: %r" % rows
assert k["checked"] == {"Ball": ["position_3d"]}, "after the click the clip keeps: %r" % k["checked"]
print("the ball's tracks listed one by one; a click unchecked its scale: %r" % k["checked"])
PY
