#!/usr/bin/env bash
# Windowed check of the demo game: a Dragimation trial (technique C) on the
# tutorial scene, dragged with xdotool; the trial must be scored and written
# to the CSV. Screenshots go to build/screenshots/game_*.png.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="$REPO/build/screenshots"
display=":$((80 + RANDOM % 9))"
work=$(mktemp -d)
mkdir -p "$out"
Xvfb "$display" -screen 0 1600x900x24 >"$work/xvfb.log" 2>&1 &
xvfb=$!
trap 'kill $xvfb 2>/dev/null || true; pkill -P $$ 2>/dev/null || true; rm -rf "$work"' EXIT
sleep 1
DISPLAY="$display" openbox >"$work/openbox.log" 2>&1 &
sleep 1
DISPLAY="$display" DRAGIMATION_DEMO_CHECK_DIR="$work" \
	"$GODOT" --path "$REPO" --rendering-driver opengl3 --audio-driver Dummy \
	--position 0,0 --resolution 1400x800 >"$work/game.log" 2>&1 &
game=$!
waited=0
while [ ! -f "$work/plan.json" ] && [ $waited -lt 90 ]; do
	sleep 1
	waited=$((waited + 1))
	kill -0 $game 2>/dev/null || break
done
if [ ! -f "$work/plan.json" ]; then
	echo "the game did not start; its log:"
	tail -n 30 "$work/game.log"
	exit 1
fi
sleep 1
DISPLAY="$display" import -window root "$out/game_before.png"
points=$(python3 -c "import json,sys; print(' '.join('%d,%d' % tuple(p) for p in json.load(open(sys.argv[1]))['points']))" "$work/plan.json")
first=${points%% *}
DISPLAY="$display" xdotool mousemove "${first%,*}" "${first#*,}"
sleep 0.3
DISPLAY="$display" xdotool mousedown 1
i=0
for p in $points; do
	DISPLAY="$display" xdotool mousemove "${p%,*}" "${p#*,}"
	sleep 0.01
	i=$((i + 1))
	if [ $i -eq 100 ]; then
		DISPLAY="$display" import -window root "$out/game_during.png"
	fi
done
DISPLAY="$display" xdotool mouseup 1
waited=0
while [ ! -f "$work/trials.csv" ] && [ $waited -lt 20 ]; do
	sleep 1
	waited=$((waited + 1))
done
sleep 1
DISPLAY="$display" import -window root "$out/game_after.png"
kill $game 2>/dev/null || true
if [ ! -f "$work/trials.csv" ]; then
	echo "no trial was recorded; the game's log:"
	tail -n 30 "$work/game.log"
	exit 1
fi
cp "$work/trials.csv" "$out/game_trials.csv"
python3 - "$work/trials.csv" <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 1, "one trial expected, got %d" % len(rows)
r = rows[0]
err = float(r["error_frames"])
assert r["technique"] == "C" and r["scene"] == "tutorial_jump", r
assert math.isfinite(err), r
print("game trial scored: %s %s trial %s, %.2f frames off the target" % (r["scene"], r["technique"], r["trial"], err))
PY
