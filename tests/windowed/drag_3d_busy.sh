#!/usr/bin/env bash
# Windowed check: the 3D drag with a busy loop on one core beside the editor
# (an animator's machine doing something else at the same time): every
# pause's mean key within a frame of the target, as every windowed check
# (on the CI machine one key of the 0.05 s take once landed 4 frames off,
# 0.85 mean; a take past the quarter frame prints its keys and frames).
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"
# A child of this shell: windowed_drag's clean-up ends it with the rest.
sh -c 'while :; do :; done' &
windowed_drag 3d
