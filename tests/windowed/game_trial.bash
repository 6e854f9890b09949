# shellcheck shell=bash
# Windowed check of the demo game: one trial on the tutorial scene with
# technique $1 (A sketch and Enter, B scrub the bar, C drag the feature),
# performed with XTest at the plan's pace; the trial must be scored and written to the CSV.
# Screenshots go to build/screenshots/game_<technique>_*.png. Sourced by the
# game_*.sh checks, which set REPO.
set -euo pipefail
technique="$1"
out="$REPO/build/screenshots"
# shellcheck source=tests/windowed/windowed_moves.bash
source "$REPO/tests/windowed/windowed_moves.bash"
display=$(free_display 80 88)
work=$(mktemp -d)
mkdir -p "$out"
start_display "$display" "$work"
trap 'kill $XVFB_PID 2>/dev/null || true; pkill -P $$ 2>/dev/null || true; rm -rf "$work"' EXIT
DISPLAY="$display" DRAGIMATION_DEMO_CHECK_DIR="$work" DRAGIMATION_DEMO_CHECK_TECHNIQUE="$technique" \
	"$GODOT" --path "$REPO" --rendering-driver opengl3 --audio-driver Dummy \
	--position 0,0 --resolution 1400x800 >"$work/game.log" 2>&1 &
game=$!
if ! wait_for_file "$work/plan.json" 90 "$game"; then
	echo "the game did not start; its log:"
	tail -n 30 "$work/game.log"
	exit 1
fi
sleep 1
DISPLAY="$display" import -window root "$out/game_${technique}_before.png"
perform_plan "$display" "$work/plan.json" "$out/game_${technique}" "$([ "$technique" = A ] && echo sketch)"
echo "(the target lasts 2.3 s)"
wait_for_file "$work/trials.csv" 20 || true
sleep 1
DISPLAY="$display" import -window root "$out/game_${technique}_after.png"
kill $game 2>/dev/null || true
if [ ! -f "$work/trials.csv" ]; then
	echo "no trial was recorded; the game's log:"
	tail -n 30 "$work/game.log"
	exit 1
fi
cp "$work/trials.csv" "$out/game_${technique}_trials.csv"
python3 - "$work/trials.csv" "$technique" <<'PY'
import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 1, "one trial expected, got %d" % len(rows)
r = rows[0]
err = float(r["error_frames"])
assert r["technique"] == sys.argv[2] and r["scene"] == "tutorial_jump", r
assert math.isfinite(err), r
# The pointer follows the target's pace exactly, 10 ms a step, after a 0.3 s
# rest after the press, departing by a whole pixel at its first step
# (xtest_pointer.py): the game must time it within a frame of the target.
assert err < 1.0, "%.2f frames off the target: the performed pace was not recorded" % err
print("game trial scored: %s %s trial %s, %.2f frames off the target" % (r["scene"], r["technique"], r["trial"], err))
PY
