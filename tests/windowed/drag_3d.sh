#!/usr/bin/env bash
# Windowed check: drag the ball along its 3D path in the real editor.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"
windowed_drag 3d
