// One timing followed by another, as one finalized time map.
#pragma once

#include "status.h"
#include "time_map.h"

namespace dragimation {

// out = then after first: out.playback_at(s) = then.playback_at(first.playback_at(s)).
// Every break of the result lies at a break of one of the two maps, in the
// time between them (first's playback, then's source); a hold in either map
// stays a hold. A break of one map a rounding error past a hold of the other
// lands on the hold's end and is dropped. Both must be finalized; a result a
// saved map may not be (a playback time below 0...) is refused as
// invalid_data.
Status compose_maps(const TimeMap &first, const TimeMap &then, TimeMap *out);

} // namespace dragimation
