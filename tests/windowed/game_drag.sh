#!/usr/bin/env bash
# Windowed check: a technique C trial in the demo game (see game_trial.bash).
# Performed as planned in whole pixels, the drag of the tutorial jump's slow
# crouch lands 0.20-0.35 frame off in the first trial and 0.29-0.65 in the
# second on a quiet machine (four runs; before the second trial's take
# started where the review left the playhead, 0.6-1.1; docs/PRECISION.md):
# within a frame in those runs but not by much, so this check guards at two.
set -euo pipefail
export WINDOWED_TARGET=2.0
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/game_trial.bash
source "$REPO/tests/windowed/game_trial.bash" C
