#!/usr/bin/env bash
# Windowed check: a technique A trial in the demo game (see game_trial.bash).
# The plan is performed as planned, whole pixels from the press on, and the
# sketch of the tutorial jump's slow crouch then lands 1.7 to 2.3 frames off
# the target (docs/PRECISION.md): the quarter frame the other checks hold is
# not met here yet, so this check guards against worse, not that target.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
export WINDOWED_TARGET=3.0
# shellcheck source=tests/windowed/game_trial.bash
source "$REPO/tests/windowed/game_trial.bash" A
