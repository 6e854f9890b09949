#!/usr/bin/env bash
# Windowed check: the demo's bouncing ball opened in the real editor, as an
# animator would, and dragged along its path (19 keys, sharp cusps).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"
windowed_drag demo
