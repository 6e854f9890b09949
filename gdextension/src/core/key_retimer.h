// Moves keys by a finalized time map: each key at source time s goes to the
// playback time at which the performance reached s (paper 4.4).
#pragma once

#include <vector>

#include "status.h"
#include "time_map.h"

namespace dragimation {

struct RetimeOptions {
	// The gap wanted between two keys of a track after retiming (seconds), so
	// a fast performance does not merge them; keys that were closer than this
	// before keep at least the gap they had.
	double min_separation = 1e-4;
	// The gap a host needs at time t is at least this times |t| (Godot treats
	// keys within 1e-5 * t as one when inserting). Never waived.
	double relative_separation = 0.0;
	// > 0: snap each new time to a multiple of this step. Two keys that would
	// share a frame are never merged: the later one moves to the next free
	// frame after the earlier (and the keys after it follow if they must). A
	// key the map leaves where it is (playback_at(t) == t) is not snapped,
	// unless the key before it lands within the gap keys keep (see below).
	double snap_step = 0.0;
};

// Times must be finite and strictly increasing (one track's keys). Without
// snapping, a key lands exactly where the map puts it unless that is closer
// to the previous key than the gap required there; only then is it pushed to
// the previous key plus that gap. The gap never depends on how far earlier
// keys were pushed, so an identity map leaves every key bit for bit.
Status retime_keys(const TimeMap &map, const std::vector<double> &times, const RetimeOptions &options, std::vector<double> *out);

// Scales bezier handle time offsets by how each key's spacing to its
// neighbour changed (Terra & Metoyer): in-handles by the spacing to the
// previous key, out-handles by the spacing to the next. A key without that
// neighbour uses the map's local rate. Values are untouched. All three
// arrays (and out_offsets, when given) must have one entry per key.
Status scale_handles(const TimeMap &map, const std::vector<double> &old_times, const std::vector<double> &new_times,
        std::vector<double> *in_offsets, std::vector<double> *out_offsets);

} // namespace dragimation
