#!/usr/bin/env bash
# Windowed check: sketch a stroke beside the path in the real editor, look at
# the green match, press Enter to apply.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"
windowed_drag sketch
