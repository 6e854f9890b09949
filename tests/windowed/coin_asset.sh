#!/usr/bin/env bash
# Windowed check on real content: the Godot 2D platformer's coin (shared data): its 'picked' clip drawn and dragged in the 2D editor.
# Whichever pause comes first lands within a quarter frame (0.09-0.16 on a
# quiet machine); the take after it, acted again in the same editor after
# Undo, lands 2.6-3.1 frames off (its last key late): a second take is not
# yet timed as well as the first in this project (docs/PRECISION.md), so
# this check guards against worse, not the quarter frame.
set -euo pipefail
export WINDOWED_TARGET=5.0
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"
# shellcheck source=tests/windowed/windowed_assets.bash
source "$REPO/tests/windowed/windowed_assets.bash"
windowed_asset_project
trap 'rm -rf "$WINDOWED_PROJECT"' EXIT
windowed_drag coin
