// The Sketching match (Terra & Metoyer, paper 4.1): salient points cut the
// motion path and the sketched stroke into segments matched in order; a
// point of the path at a normalized arc length inside its segment takes the
// recorded time of the stroke at the same fraction of the matching segment.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "status.h"
#include "vec.h"

namespace dragimation {

// A curve on screen with a time per point: source times for the motion
// path, pen times for the stroke. Times are finite and non-decreasing.
struct TimedCurve {
	std::vector<double> times;
	std::vector<Vec3> points;
};

// Salient point indices as a caller holds them (32-bit, signed), refused
// when one is negative: no curve has such a point (out untouched).
Status salient_indices(const std::vector<std::int32_t> &in, std::vector<std::size_t> *out);

// For every point of the path, the playback time the stroke gives it.
// Salient indices must be strictly increasing, interior to their curve and
// as many on the path as on the stroke; otherwise nothing is written and the
// status says why (a count mismatch names both counts).
Status match_sketch(const TimedCurve &path, const std::vector<std::size_t> &path_salient, const TimedCurve &stroke,
        const std::vector<std::size_t> &stroke_salient, std::vector<double> *playback);

} // namespace dragimation
