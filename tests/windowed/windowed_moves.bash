# shellcheck shell=bash
# What the windowed checks do with the pointer and files, shared.

# The pauses after the press each check performs its plan with: a quick
# reaction and a slow one.
WINDOWED_PAUSES="${WINDOWED_PAUSES:-0.05 0.3}"
# How many frames (30 fps) a check's mean key may be off the target before
# it fails: a frame. The quarter frame is reported beside each figure, met
# or not, but not yet held: in one run the Fox's drag had one key of 23
# three frames off (0.38 mean), and under a load average of 9 on two cores
# the 3D drag and the demo scene came out 0.3-0.4 (docs/PRECISION.md). A
# check that does not hold a frame yet sets its own guard and says why.
WINDOWED_TARGET="${WINDOWED_TARGET:-1.0}"

# Performs the plan ($2: JSON with "points", 10 ms apart) as one
# press-drag-release at an exact wall-clock pace (xtest_pointer.py: XTest
# from one process, each move at its planned time, after resting $5 s
# after the press; when each move was sent logged to $3_moves.json),
# screenshots $3_during.png; a sketch ($4 = sketch) then waits for Apply:
# screenshot $3_matched.png, then Enter.
perform_plan() {
	local display="$1" plan="$2" shots="$3" kind="${4:-drag}" pause="${5:-0.3}"
	# Debian's python3 has python3-xlib, whatever python3 is first on PATH.
	# A hand is not held up by the scheduler: where the machine allows it,
	# the pointer's process runs at real-time priority (the X server and the
	# editor do not), so its moves keep their plan even under load.
	local rt=()
	chrt -f 10 true 2>/dev/null && rt=(chrt -f 10)
	DISPLAY="$display" "${rt[@]}" /usr/bin/python3 "$REPO/tests/windowed/xtest_pointer.py" "$plan" "${shots}_during.png" \
		--pause "$pause" --log "${shots}_moves.json"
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

# Prints a display in :$1..:$2 that no X server holds (other runs on this
# machine use the same range; a taken one would get this run's pointer).
free_display() {
	local n
	for n in $(shuf -i "$1-$2"); do
		if [ ! -e "/tmp/.X$n-lock" ] && [ ! -e "/tmp/.X11-unix/X$n" ]; then
			echo ":$n"
			return 0
		fi
	done
	echo "no free X display in :$1..:$2" >&2
	return 1
}

# Starts Xvfb on display $1 (1600x900) with a window manager (without one
# the editor never gets a drag's release), logs in folder $2; sets XVFB_PID.
# Fails when Xvfb does not start (the display was taken after all).
start_display() {
	Xvfb "$1" -screen 0 1600x900x24 >"$2/xvfb.log" 2>&1 &
	XVFB_PID=$!
	sleep 1
	if ! kill -0 "$XVFB_PID" 2>/dev/null; then
		echo "Xvfb did not start on $1 (rerun); its log:" >&2
		cat "$2/xvfb.log" >&2
		return 1
	fi
	DISPLAY="$1" openbox >"$2/openbox.log" 2>&1 &
	sleep 1
}
