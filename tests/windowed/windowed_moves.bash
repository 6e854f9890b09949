# shellcheck shell=bash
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
