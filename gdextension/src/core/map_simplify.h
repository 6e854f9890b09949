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
// at map's tuples), the chords chosen between the tuples as they are
// rounded: each tuple's times to multiples of quantum (a hold's source time
// excepted: a hold moved is out of tolerance at every source time it
// passes; its playback times a hundred times finer), its source time a
// hundred times finer, then ten thousand times, then not at all where
// coarser would put it out of tolerance of map or out of order; every result
// checked against map at every tuple of both, and rounded finer beside a
// miss (at worst the chords between exact tuples). map must be finalized;
// out may be map.
Status simplify_map(const TimeMap &map, double tolerance, double quantum, TimeMap *out);

} // namespace dragimation
