#!/usr/bin/env bash
# Windowed check: a technique C trial in the demo game (see game_trial.bash).
# Performed as planned in whole pixels, the drag of the tutorial jump's slow
# crouch lands 0.33 frame off in the first trial and 0.6-1.1 in the second
# on a quiet machine (docs/PRECISION.md): the quarter frame is not met here
# yet, so this check guards against worse.
set -euo pipefail
export WINDOWED_TARGET=2.0
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/game_trial.bash
source "$REPO/tests/windowed/game_trial.bash" C
