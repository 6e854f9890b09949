#!/usr/bin/env bash
# Windowed check: a technique A trial in the demo game (see game_trial.bash).
# The plan is performed as planned, whole pixels from the press on, and the
# sketch of the tutorial jump's slow crouch lands 0.06-0.16 frame off the
# target after a 0.05 s pause and 0.06-0.16 after 0.3 s in four runs at a
# load of 1-3.7, its clock read from every report of the stroke and its
# departure in the middle of the report before the first at the press
# pixel (0.12-0.51 and 0.08-0.50 before, 0.08-0.74 before the reports at
# the press pixel bounded it, 1.7-2.3 before the stroke was read where its
# pixel crossings put the hand; docs/PRECISION.md): the quarter frame is
# printed and was met in those runs; like the other checks this one guards
# at one frame.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/game_trial.bash
source "$REPO/tests/windowed/game_trial.bash" A
