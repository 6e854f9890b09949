# shellcheck shell=bash
# What the windowed checks do with the pointer and files, shared.

# Moves the pointer through "x,y" points 10 ms apart in one xdotool process
# (one process per point is several times slower than the pace asked for),
# taking a screenshot to $3 a third of the way in without pausing the moves.
move_along() {
	local display="$1" points="$2" shot="$3" args=() p n=0
	for p in $points; do
		args+=(mousemove "${p%,*}" "${p#*,}" sleep 0.01)
		n=$((n + 1))
	done
	(sleep "$(python3 -c "print($n * 0.012 / 3)")" && DISPLAY="$display" import -window root "$shot") &
	local shooter=$!
	DISPLAY="$display" xdotool "${args[@]}"
	wait "$shooter" || true
}

# Performs the plan ($2: JSON with "points") as one press-drag-release,
# screenshots $3_during.png; a sketch ($4 = sketch) then waits for Apply:
# screenshot $3_matched.png, then Enter.
perform_plan() {
	local display="$1" plan="$2" shots="$3" kind="${4:-drag}" points first started
	points=$(python3 -c "import json,sys; print(' '.join('%d,%d' % tuple(p) for p in json.load(open(sys.argv[1]))['points']))" "$plan")
	first=${points%% *}
	DISPLAY="$display" xdotool mousemove "${first%,*}" "${first#*,}"
	sleep 0.3
	DISPLAY="$display" xdotool mousedown 1
	started=$(date +%s.%N)
	move_along "$display" "$points" "${shots}_during.png"
	echo "performed in $(python3 -c "import time; print('%.2f' % (time.time() - $started))") s"
	DISPLAY="$display" xdotool mouseup 1
	if [ "$kind" = "sketch" ]; then
		sleep 1.5
		DISPLAY="$display" import -window root "${shots}_matched.png"
		DISPLAY="$display" xdotool key Return
	fi
}

# Waits up to $2 seconds for file $1, and no longer than process $3 (when
# given) lives; false when it never came.
wait_for_file() {
	local waited=0
	while [ ! -f "$1" ] && [ $waited -lt "$2" ]; do
		sleep 1
		waited=$((waited + 1))
		if [ -n "${3:-}" ] && ! kill -0 "$3" 2>/dev/null; then
			break
		fi
	done
	[ -f "$1" ]
}

# Starts Xvfb on display $1 (1600x900) with a window manager (without one
# the editor never gets a drag's release), logs in folder $2; sets XVFB_PID.
start_display() {
	Xvfb "$1" -screen 0 1600x900x24 >"$2/xvfb.log" 2>&1 &
	XVFB_PID=$!
	sleep 1
	DISPLAY="$1" openbox >"$2/openbox.log" 2>&1 &
	sleep 1
}
