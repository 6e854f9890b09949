# shellcheck shell=bash
# Windowed check of the demo game: trials on the tutorial scene with
# technique $1 (A sketch and Enter, B scrub the bar, C drag the feature),
# performed with XTest at the plan's pace, one per pause after the press
# (WINDOWED_PAUSES); each must be scored, written to the CSV and within
# WINDOWED_TARGET frames of the target.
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
# One trial per pause after the press; each is scored on its own row.
n=0
for pause in $WINDOWED_PAUSES; do
	n=$((n + 1))
	shots="$out/game_${technique}"
	[ "$n" -gt 1 ] && shots="$out/game_${technique}_$n"
	perform_plan "$display" "$work/plan.json" "$shots" "$([ "$technique" = A ] && echo sketch)" "$pause"
	for _ in $(seq 20); do
		[ -f "$work/trials.csv" ] && [ "$(($(wc -l <"$work/trials.csv") - 1))" -ge "$n" ] && break
		sleep 1
	done
	sleep 1
done
echo "(the target lasts 2.3 s)"
DISPLAY="$display" import -window root "$out/game_${technique}_after.png"
kill $game 2>/dev/null || true
if [ ! -f "$work/trials.csv" ]; then
	echo "no trial was recorded; the game's log:"
	tail -n 30 "$work/game.log"
	exit 1
fi
cp "$work/trials.csv" "$out/game_${technique}_trials.csv"
python3 - "$work/trials.csv" "$technique" "$WINDOWED_TARGET" $WINDOWED_PAUSES <<'PY'
import csv, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
target, pauses = float(sys.argv[3]), sys.argv[4:]
assert len(rows) == len(pauses), "one trial per pause expected (%d), got %d" % (len(pauses), len(rows))
failed = []
for r, pause in zip(rows, pauses):
    err = float(r["error_frames"])
    assert r["technique"] == sys.argv[2] and r["scene"] == "tutorial_jump", r
    assert math.isfinite(err), r
    # The pointer follows the target's pace exactly, 10 ms a step as planned
    # in whole pixels, after the pause after the press: the game must time
    # it where the plan put it.
    print("game trial scored: %s %s trial %s, pause %s s: %.2f frames off the target (the quarter frame: %s)" % (r["scene"], r["technique"], r["trial"], pause, err, "met" if err <= 0.25 else "missed"))
    if not err <= target:
        failed.append("pause %s s: %.2f frames off (target %.2f)" % (pause, err, target))
assert not failed, "; ".join(failed)
PY
