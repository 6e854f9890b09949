#!/usr/bin/env bash
# Windowed check on real content: the skinned Fox (shared data): a front paw's path in the 3D editor (Walk clip), the bone picked in the dock; the imported clip saved to its own file, then dragged.
# Both takes within a frame of the target, as every windowed check (0.02-0.10
# in eight takes after events handed over a frame late were timed where they
# happened; before, now and then one key of the 23 landed 3-5 frames off,
# 0.38-0.79 mean).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"
# shellcheck source=tests/windowed/windowed_assets.bash
source "$REPO/tests/windowed/windowed_assets.bash"
windowed_asset_project
trap 'rm -rf "$WINDOWED_PROJECT"' EXIT
windowed_drag fox
