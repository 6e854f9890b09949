# shellcheck shell=bash
# A real click on the feature in the windowed editor (click_driver.gd): with
# the tool on, the click must select the node under the pointer (the pad), as
# Godot does without the plugin, and retime nothing. Screenshots
# build/screenshots/click_$1_{before,after}.png. Needs GODOT and REPO.
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"

windowed_click() {
	local mode="$1" out="$REPO/build/screenshots" display work x y
	display=$(free_display 90 98)
	work=$(mktemp -d)
	mkdir -p "$out"
	start_display "$display" "$work"
	# shellcheck disable=SC2064
	# EXIT too: a failing step ends the script without returning.
	trap "kill $XVFB_PID 2>/dev/null || true; pkill -P $$ 2>/dev/null || true; rm -rf '$work' || true" RETURN EXIT
	rm -f "$REPO"/.godot/editor/ball_*-editstate-*.cfg
	DISPLAY="$display" DRAGIMATION_EDITOR_TESTS=res://tests/windowed/click_driver.gd \
		DRAGIMATION_WINDOWED_DIR="$work" DRAGIMATION_WINDOWED_MODE="$mode" \
		"$GODOT" --editor --path "$REPO" --rendering-driver opengl3 --position 0,0 \
		--resolution 1600x900 >"$work/editor.log" 2>&1 &
	local editor=$!
	if ! wait_for_file "$work/at.json" 180 "$editor"; then
		echo "the editor did not get ready; its log:"
		tail -n 40 "$work/editor.log"
		return 1
	fi
	read -r x y < <(python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(int(round(r['x'])), int(round(r['y'])))" "$work/at.json")
	DISPLAY="$display" xdotool mousemove "$x" "$y"
	sleep 1
	DISPLAY="$display" import -window root "$out/click_${mode}_before.png"
	DISPLAY="$display" xdotool click 1
	sleep 1
	DISPLAY="$display" import -window root "$out/click_${mode}_after.png"
	touch "$work/clicked"
	wait_for_file "$work/result.json" 60 "$editor" || true
	touch "$work/done"
	wait "$editor" 2>/dev/null || true
	if [ ! -f "$work/result.json" ]; then
		echo "no result from the editor; its log:"
		tail -n 40 "$work/editor.log"
		return 1
	fi
	cp "$work/result.json" "$out/click_${mode}_result.json"
	python3 - "$work/result.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
print("after the click the editor selected %r (the tool said %r)" % (r["selected"], r["message"]))
assert r["selected"] == ["Pad"], "the click did not reach Godot's selection: %r" % r["selected"]
assert not r["armed"], "a drag is still armed after the click"
assert not r["retimed"], "a click retimed the animation"
PY
}
