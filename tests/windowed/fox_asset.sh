#!/usr/bin/env bash
# Windowed check on real content: the skinned Fox (shared data): a front paw's path in the 3D editor (Walk clip), the bone picked in the dock; the imported clip saved to its own file, then dragged.
# Each take has come out 0.02-0.08 frame off in most runs, but now and then
# one key of the 23 lands 3-5 frames off (a mean of 0.38 for the first take
# in one run, 0.79 for the take acted again after Undo in another;
# docs/PRECISION.md): this check guards against worse than that.
set -euo pipefail
export WINDOWED_TARGET=3.0
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"
# shellcheck source=tests/windowed/windowed_assets.bash
source "$REPO/tests/windowed/windowed_assets.bash"
windowed_asset_project
trap 'rm -rf "$WINDOWED_PROJECT"' EXIT
windowed_drag fox
