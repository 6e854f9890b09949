// The strict schema of a saved time map (a Dictionary, as JSON gives it).
#pragma once

#include "../binding/builtins.h"
#include "../core/status.h"
#include "../core/time_map.h"

namespace dragimation {

// Reads {"format": "dragimation-time-map", "version": 1, "source": [...],
// "playback": [...]} into out, or refuses it (out untouched): the format
// string exact, the version exactly the number 1, both lists of numbers (no
// strings, null, bools, lists or objects); what the numbers must be is
// TimeMap::assign_saved's. Every refusal is Code::invalid_data: whatever is
// wrong with a file's content is bad data.
Status read_time_map(const gdx::Dictionary &d, TimeMap *out);

} // namespace dragimation
