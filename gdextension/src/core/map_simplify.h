// A finalized time map kept compactly: as few of its tuples as stay within a
// tolerance of it, rounded to a short resolution where that stays within it.
#pragma once

#include "status.h"
#include "time_map.h"

namespace dragimation {

// out = the fewest tuples of map (its first and last, every hold's first
// and last, every tuple whose playback equals its source, and the bends
// needed) whose playback_at is within 0.9 tolerance of map's at every source
// time (both maps are linear between their tuples, so the error is checked
// at map's tuples); then each tuple's times rounded to multiples of quantum
// (playback always; source where the slope beside it keeps the change far
// inside the tolerance), kept only if the result is still within tolerance
// at every tuple of both maps. map must be finalized; out may be map.
Status simplify_map(const TimeMap &map, double tolerance, double quantum, TimeMap *out);

} // namespace dragimation
