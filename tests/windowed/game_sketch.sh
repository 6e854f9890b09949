#!/usr/bin/env bash
# Windowed check: a technique A trial in the demo game (see game_trial.bash).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/game_trial.bash
source "$REPO/tests/windowed/game_trial.bash" A
