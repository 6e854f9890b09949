# shellcheck shell=bash
# Runs the real editor under Xvfb with a window manager, drags with XTest
# (xtest_pointer.py) along the path the driver reports, and saves screenshots. Sourced by the
# windowed checks; needs GODOT and REPO.
# shellcheck source=tests/windowed/windowed_moves.bash
source "$REPO/tests/windowed/windowed_moves.bash"

# Frames the path as an animator would: in 3D the front view (the path lies in
# the XY plane, so it is parallel to the view), zoomed out from the selection.
set_view() {
	local display="$1" mode="$2" ready="$3" cx cy
	read -r cx cy < <(python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(int(r['x']+r['w']/2), int(r['y']+r['h']/2))" "$ready")
	DISPLAY="$display" xdotool mousemove "$cx" "$cy"
	sleep 0.5
	if [ "$mode" = "fox" ]; then
		# Side view (the fox faces +Z); F centres the view on the selection,
		# a box around the paw's path; an orthographic view keeps its
		# zoom, so zoom out until the fox shows around it.
		DISPLAY="$display" xdotool key KP_3
		sleep 0.5
		DISPLAY="$display" xdotool key f
		sleep 0.5
		DISPLAY="$display" xdotool click --repeat 15 --delay 50 5
	elif [ "$mode" = "coin" ]; then
		# The coin's path is 42 px: zoom in on it.
		DISPLAY="$display" xdotool key f
		sleep 0.5
		DISPLAY="$display" xdotool click --repeat 14 --delay 60 4
	elif [ "$mode" != "2d" ]; then
		DISPLAY="$display" xdotool key KP_1
		sleep 0.5
		# Zoom out until the 6 m wide path spans most of the viewport.
		DISPLAY="$display" xdotool click --repeat 3 --delay 100 5
	fi
	sleep 1
}

windowed_drag() {
	local mode="$1" out="$REPO/build/screenshots" project="${WINDOWED_PROJECT:-$REPO}"
	local display work
	display=$(free_display 90 98)
	work=$(mktemp -d)
	mkdir -p "$out"
	start_display "$display" "$work"
	# shellcheck disable=SC2064
	# Each step may find its process gone already; none of that is a failure.
	# EXIT too: a failing step ends the script without returning.
	trap "kill $XVFB_PID 2>/dev/null || true; pkill -P $$ 2>/dev/null || true; rm -rf '$work' || true" RETURN EXIT
	# Start from the editor's default view of the test scenes, not one left
	# by an earlier (headless) session.
	rm -f "$project"/.godot/editor/ball_*-editstate-*.cfg
	DISPLAY="$display" DRAGIMATION_EDITOR_TESTS=res://tests/windowed/windowed_driver.gd \
		DRAGIMATION_WINDOWED_DIR="$work" DRAGIMATION_WINDOWED_MODE="$mode" \
		"$GODOT" --editor --path "$project" --rendering-driver opengl3 --position 0,0 \
		--resolution 1600x900 >"$work/editor.log" 2>&1 &
	local editor=$!
	if wait_for_file "$work/ready.json" 180 "$editor"; then
		set_view "$display" "$mode" "$work/ready.json"
		touch "$work/view_set"
	fi
	if [ "$mode" = "fox" ] && wait_for_file "$work/bone_picker.json" 60 "$editor"; then
		# The Bone list by hand: open it, walk down to the paw, choose it.
		local bx by down
		read -r bx by down < <(python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(int(r['x']), int(r['y']), r['down'])" "$work/bone_picker.json")
		DISPLAY="$display" xdotool mousemove "$bx" "$by" click 1
		sleep 0.8
		DISPLAY="$display" import -window root "$out/${mode}_bone_list.png"
		# The list opens with no item focused: the first Down reaches item 0.
		DISPLAY="$display" xdotool key --repeat "$((down + 1))" --delay 80 Down
		DISPLAY="$display" xdotool key Return
		touch "$work/bone_picked"
	fi
	wait_for_file "$work/plan.json" 60 "$editor" || true
	[ -f "$work/plan.json" ] && cp "$work/plan.json" "$out/${mode}_plan.json"
	if [ ! -f "$work/plan.json" ]; then
		echo "the editor did not get ready; its log:"
		tail -n 40 "$work/editor.log"
		return 1
	fi
	sleep 2
	DISPLAY="$display" import -window root "$out/${mode}_before.png"
	perform_plan "$display" "$work/plan.json" "$out/${mode}" "$([ "$mode" = sketch ] && echo sketch)"
	# A check may go on in the same editor (it defines after_perform).
	if [ "$(type -t after_perform)" = function ]; then
		after_perform "$display" "$work" "$out" "$editor"
	fi
	wait_for_file "$work/result.json" 60 || true
	sleep 1
	DISPLAY="$display" import -window root "$out/${mode}_after.png"
	touch "$work/done"
	wait $editor 2>/dev/null || true
	if [ ! -f "$work/result.json" ]; then
		echo "no result from the editor; its log:"
		tail -n 40 "$work/editor.log"
		return 1
	fi
	cp "$work/result.json" "$out/${mode}_result.json"
	cp "$work/plan.json" "$out/${mode}_plan.json"
	python3 - "$work/result.json" "$work/plan.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
before, after = r["keys_before"], r["keys_after"]
assert len(after) == len(before), "key count changed: %r -> %r" % (before, after)
assert all(b > a for a, b in zip(after, after[1:])), "keys out of order: %r" % after
assert after != before, "the performance did not retime the animation (%s)" % r["message"]
if r.get("target_keys"):
    # The pointer followed the target's pace exactly, 10 ms a step, after a
    # 0.3 s rest after the press, departing by a whole pixel at its first
    # step (xtest_pointer.py): the retime must land within a frame of it.
    target = r["target_keys"]
    error = sum(abs(a - t) for a, t in zip(after, target)) / len(after) * 30.0
    print("%.2f frames off the target timing (30 fps)" % error)
    assert error < 1.0, "%.2f frames off: the performed pace was not what the retime recorded" % error
if r.get("imported_message"):
    print("the dock said of the imported clip: %s" % r["imported_message"])
if r.get("bone", -1) >= 0:
    print("timed bone %s of clip %s" % (r["bone_name"], r["animation"]))
if r.get("animation") == "Walk":
    assert r["bone_name"] == "b_RightHand_08", "the paw was not picked in the Bone list: %r" % r["bone_name"]
if "matched_message" in r and r["matched_message"]:
    print("before Apply the dock said: %s" % r["matched_message"])
def show(keys):
    keys = [round(t, 3) for t in keys]
    return repr(keys) if len(keys) <= 12 else "%d keys %r ... %r" % (len(keys), keys[:4], keys[-2:])
print("retimed: %s -> %s" % (show(before), show(after)))
PY
}
