#!/usr/bin/env bash
# Windowed check: the 3D drag with a busy loop on one core beside the editor
# (an animator's machine doing something else at the same time): every
# pause's mean key within half a frame of the target.
set -euo pipefail
REPO="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
export WINDOWED_TARGET=0.5
# shellcheck source=tests/windowed/windowed_lib.bash
source "$REPO/tests/windowed/windowed_lib.bash"
# A child of this shell: windowed_drag's clean-up ends it with the rest.
sh -c 'while :; do :; done' &
windowed_drag 3d
