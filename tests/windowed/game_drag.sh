#!/usr/bin/env bash
# Windowed check: a technique C trial in the demo game (see game_trial.bash).
# Performed as planned in whole pixels, the drag of the tutorial jump's slow
# crouch lands 0.11-0.23 frame off in the first trial (a 0.05 s pause) and
# 0.07-0.13 in the second (0.3 s) on a quiet machine (three runs, since the
# departure is bounded by the reports at the press pixel; 0.23-0.53 before,
# docs/PRECISION.md): the quarter frame is printed, and like the other drags
# this check guards at one frame, above what a loaded machine adds.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/game_trial.bash
source "$REPO/tests/windowed/game_trial.bash" C
