// Moves keys by a finalized time map: each key at source time s goes to the
// playback time at which the performance reached s (paper 4.4).
#pragma once

#include <vector>

#include "status.h"
#include "time_map.h"

namespace dragimation {

struct RetimeOptions {
	// No two keys of a track may end closer than this (seconds): a fast
	// performance must never merge keys.
	double min_separation = 1e-4;
	// The gap also grows with the time itself by this factor, for hosts that
	// treat keys within a relative epsilon as one (Godot merges keys closer
	// than 1e-5 * t when inserting).
	double relative_separation = 0.0;
	// > 0: snap each new time to a multiple of this step. Two keys that would
	// share a frame are never merged: the later one moves to the next free
	// frame after the earlier (and the keys after it follow if they must).
	double snap_step = 0.0;
};

// Times must be finite and strictly increasing (one track's keys).
Status retime_keys(const TimeMap &map, const std::vector<double> &times, const RetimeOptions &options, std::vector<double> *out);

// Scales bezier handle time offsets by how each key's spacing to its
// neighbour changed (Terra & Metoyer): in-handles by the spacing to the
// previous key, out-handles by the spacing to the next. A key without that
// neighbour uses the map's local rate. Values are untouched.
void scale_handles(const TimeMap &map, const std::vector<double> &old_times, const std::vector<double> &new_times,
        std::vector<double> *in_offsets, std::vector<double> *out_offsets);

} // namespace dragimation
