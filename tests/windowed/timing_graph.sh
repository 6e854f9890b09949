#!/usr/bin/env bash
# Windowed check: drag the ball along its 3D path in the real editor, then
# drag a beat of the dock's timing graph with the pointer; screenshots of the
# dock with the graph before and after (build/screenshots/graph_*.png). Then
# Time: Checked tracks, and a click checks the Post track in the list
# (graph_tracks.png).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"

# The dock's rectangle from graph.json ($1) as an ImageMagick crop geometry.
dock_crop() {
	python3 -c "import json,sys; x,y,w,h=json.load(open(sys.argv[1]))['dock']; print('%dx%d+%d+%d' % (w,h,x,y))" "$1"
}

after_perform() {
	local display="$1" work="$2" out="$3" editor="$4" from to crop
	if ! wait_for_file "$work/graph.json" 60 "$editor"; then
		echo "the editor did not show the timing graph"
		return 0
	fi
	sleep 1
	crop=$(dock_crop "$work/graph.json")
	DISPLAY="$display" import -window root -crop "$crop" +repage "$out/graph_acted.png"
	read -r from to < <(python3 -c "import json,sys; g=json.load(open(sys.argv[1])); print('%d,%d %d,%d' % tuple(g['from'] + g['to']))" "$work/graph.json")
	DISPLAY="$display" xdotool mousemove "${from%,*}" "${from#*,}"
	sleep 0.3
	DISPLAY="$display" xdotool mousedown 1
	local points
	points=$(python3 -c "
fx, fy, tx, ty = map(int, '${from/,/ } ${to/,/ }'.split())
print(' '.join('%d,%d' % (round(fx + (tx - fx) * i / 20), round(fy + (ty - fy) * i / 20)) for i in range(1, 21)))")
	# A beat is moved by hand, not acted: the pace does not matter here.
	local p n=0
	for p in $points; do
		DISPLAY="$display" xdotool mousemove "${p%,*}" "${p#*,}"
		sleep 0.03
		n=$((n + 1))
		[ "$n" -eq 10 ] && DISPLAY="$display" import -window root "$out/graph_dragging.png"
	done
	sleep 0.2
	DISPLAY="$display" xdotool mouseup 1
	sleep 1
	DISPLAY="$display" import -window root -crop "$crop" +repage "$out/graph_edited.png"
	touch "$work/graph_dragged"
	if ! wait_for_file "$work/tracks.json" 60 "$editor"; then
		echo "the editor did not show the checked list"
		return 0
	fi
	sleep 1
	local post
	post=$(python3 -c "import json,sys; print('%d %d' % tuple(json.load(open(sys.argv[1]))['post']))" "$work/tracks.json")
	DISPLAY="$display" xdotool mousemove "${post% *}" "${post#* }" click 1
	sleep 1
	crop=$(dock_crop "$work/tracks.json")
	DISPLAY="$display" import -window root -crop "$crop" +repage "$out/graph_tracks.png"
	touch "$work/tracks_clicked"
}

windowed_drag graph
python3 - "$REPO/build/screenshots/graph_result.json" <<'PY'
import json, sys
g = json.load(open(sys.argv[1]))["graph"]
assert g, "the driver did not get to the timing graph"
retimed, edited, beat = g["keys_retimed"], g["keys_edited"], g["beat"]
assert g["passes"] == ["drag", "move beat"], "kept passes: %r" % g["passes"]
assert g["action"] == "Dragimation: move beat", "undo step: %r" % g["action"]
assert abs(edited[beat] - g["moved_to"]) < 0.02, "beat %d at %s, dragged to %s" % (beat, edited[beat], g["moved_to"])
assert abs(edited[beat - 1] - retimed[beat - 1]) < 1e-3 and abs(edited[beat + 1] - retimed[beat + 1]) < 1e-3, \
    "the neighbours moved: %r -> %r" % (retimed, edited)
print("beat %d of %d dragged on the graph: %.3f s -> %.3f s" % (beat + 1, g["beats"], retimed[beat], edited[beat]))
t = g["tracks"]
assert t["checked"] == ["Ball", "Post"], "the click checked: %r" % t["checked"]
assert t["action"] == "Dragimation: tracks to time", "undo step: %r" % t["action"]
print("a click checked the Post track: %r" % t["checked"])
PY
