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
		DRAGIMATION_WINDOWED_DIR="$work" DRAGIMATION_WINDOWED_MODE="$mode" DRAGIMATION_WINDOWED_PAUSES="$WINDOWED_PAUSES" \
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
	# The plan once per pause: the driver undoes each retime before the next.
	local pause n=0 shots
	for pause in $WINDOWED_PAUSES; do
		n=$((n + 1))
		shots="$out/${mode}"
		[ "$n" -gt 1 ] && shots="$out/${mode}_$n"
		if [ "$n" -gt 1 ] && ! wait_for_file "$work/ready_$n" 60 "$editor"; then
			echo "the editor did not undo performance $((n - 1)); its log:"
			tail -n 40 "$work/editor.log"
			return 1
		fi
		sleep 1
		perform_plan "$display" "$work/plan.json" "$shots" "$([ "$mode" = sketch ] && echo sketch)" "$pause"
		wait_for_file "$work/result_$n.json" 60 "$editor" || true
	done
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
	for f in "$work"/result_*.json; do
		cp "$f" "$out/${mode}_$(basename "$f")"
	done
	python3 - "$work" "$WINDOWED_TARGET" "$out/${mode}" $WINDOWED_PAUSES <<'PY'
import bisect, json, os, sys
work, target, pauses, shots = sys.argv[1], float(sys.argv[2]), sys.argv[4:], sys.argv[3]
final = json.load(open(os.path.join(work, "result.json")))
plan = json.load(open(os.path.join(work, "plan.json")))


def pointer_targets(keys, n):
    """When the pointer showed each key's source time, seconds after it set
    off: the plan's point showing it, at the time that move was sent."""
    log = moves_log(n)
    start = log["press"] + log["pause"]
    sent = [0.0] + [m[3] - start for m in log["moves"]]
    sources = plan["sources"]
    out = []
    for k in keys:
        i = min(max(bisect.bisect_left(sources, k), 1), len(sources) - 1)
        span = sources[i] - sources[i - 1]
        u = (k - sources[i - 1]) / span if span > 0 else 1.0
        out.append(sent[i - 1] + u * (sent[i] - sent[i - 1]))
    return out


def moves_log(n):
    return json.load(open(shots + ("_moves.json" if n == 1 else "_%d_moves.json" % n)))


def show_frames(r, n, keys, after):
    """What a take that missed the quarter frame leaves to read: each key's
    error, and the editor frames around the worst key (when each burst was
    handled, seconds after the pointer set off, its events, and how many
    moves had been sent by then)."""
    log = moves_log(n)
    start = log["press"] + log["pause"]
    sent = [m[3] - start for m in log["moves"]]
    print("    keys (pointer's clock -> retimed, frames off): %s" % ", ".join(
        "%.3f -> %.3f (%+.2f)" % (t, a, (a - t) * 30.0) for t, a in zip(keys, after)))
    frames = []
    for _, frame, wall in r.get("arrivals", []):
        if frames and frames[-1][0] == frame:
            frames[-1][2] += 1
        else:
            frames.append([frame, wall - start, 1])
    worst = max(range(len(keys)), key=lambda i: abs(after[i] - keys[i]))
    # The frames from the press to the first motion, then a dozen either side
    # of the one that handled the worst key's moment.
    at = min(range(len(frames)), key=lambda i: abs(frames[i][1] - keys[worst])) if frames else 0
    early = [f for f in frames[:at] if f[1] <= 0.1][:8]
    near = early + [f for f in frames[max(0, at - 12):at + 12] if f not in early]
    if r.get("shown_at_start", 0.0):
        print("    the take started from source %.3f s, where the clip's playhead was" % r["shown_at_start"])
    acted = r.get("acted", [])
    if acted:
        # Where the acted map put a few source times against when the pointer
        # showed them (both seconds after the map's and the pointer's start).
        sources = [acted[0][0] + (acted[-1][0] - acted[0][0]) * k / 8.0 for k in range(9)]
        shown = pointer_targets(sources, n)
        def played(s):
            i = min(max(bisect.bisect_left([a[0] for a in acted], s), 1), len(acted) - 1)
            (s0, p0), (s1, p1) = acted[i - 1], acted[i]
            return p0 + (p1 - p0) * ((s - s0) / (s1 - s0) if s1 > s0 else 1.0)
        print("    acted map (source: pointer -> map, frames off): %s" % ", ".join(
            "%.3f: %.3f -> %.3f (%+.2f)" % (s, t, played(s) - played(sources[0]), (played(s) - played(sources[0]) - t) * 30.0)
            for s, t in zip(sources, shown)))
    print("    frames (id, handled at, events, moves sent by then): %s" % "; ".join(
        "%d %+.3f %d %d" % (f[0], f[1], f[2], bisect.bisect_right(sent, f[1])) for f in near))


failed = []
for n, pause in enumerate(pauses, start=1):
    path = os.path.join(work, "result_%d.json" % n)
    if not os.path.exists(path):
        failed.append("performance %d (pause %s s) gave no result" % (n, pause))
        continue
    r = json.load(open(path))
    before, after = r["keys_before"], r["keys_after"]
    assert len(after) == len(before), "key count changed: %r -> %r" % (before, after)
    assert all(b > a for a, b in zip(after, after[1:])), "keys out of order: %r" % after
    assert after != before, "the performance did not retime the animation (%s)" % r["message"]
    if r.get("target_keys"):
        # The pointer followed the target's pace, 10 ms a step as planned in
        # whole pixels, after the pause after the press: every key must land
        # where the pointer showed its source time, by the pointer's own
        # clock (when each move was sent, which the plan's time is not on a
        # busy machine).
        keys = pointer_targets(before, n)
        error = sum(abs(a - t) for a, t in zip(after, keys)) / len(after) * 30.0
        worst = max(abs(a - t) for a, t in zip(after, keys)) * 30.0
        planned = sum(abs(a - t) for a, t in zip(after, r["target_keys"])) / len(after) * 30.0
        print("pause %s s: %.2f frames off the target timing (30 fps; worst key %.2f; %.2f off the plan's times; the quarter frame: %s)" % (pause, error, worst, planned, "met" if error <= 0.25 else "missed"))
        if not error <= 0.25:
            show_frames(r, n, keys, after)
        if not error <= target:
            failed.append("pause %s s: %.2f frames off (target %.2f)" % (pause, error, target))
r = final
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
print("retimed: %s -> %s" % (show(r["keys_before"]), show(r["keys_after"])))
assert not failed, "; ".join(failed)
PY
}
