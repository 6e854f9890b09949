#!/usr/bin/env bash
# Windowed check on real content: the Godot 2D platformer's coin (shared data): its 'picked' clip drawn and dragged in the 2D editor.
# Both takes, the second acted again in the same editor after Undo, within a
# frame of the target (the quarter frame reported): the second take once
# started where the review had left the clip's playhead (a player with no
# clip assigned keeps the timed one), 1.5-6 frames late.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"
# shellcheck source=tests/windowed/windowed_assets.bash
source "$REPO/tests/windowed/windowed_assets.bash"
windowed_asset_project
trap 'rm -rf "$WINDOWED_PROJECT"' EXIT
windowed_drag coin
