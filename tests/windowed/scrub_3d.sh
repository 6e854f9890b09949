#!/usr/bin/env bash
# Windowed check: scrub the dock's timeline in the real editor.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"
windowed_drag scrub
