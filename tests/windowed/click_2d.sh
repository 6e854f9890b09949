#!/usr/bin/env bash
# Windowed check: a click on the feature selects what lies under it (2d editor).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/click_lib.bash
source "$REPO/tests/windowed/click_lib.bash"
windowed_click 2d
