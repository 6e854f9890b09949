// The arc lengths a whole drag reached, fitted once it is over: the
// non-decreasing assignment of every cursor event to a point of the path
// that minimises the summed squared distances (a dynamic programme over a
// band around the live projection), each then refined onto the segments
// beside its point.
//
// Live, a drag must answer each event from the events before it, so where
// the hand rounds off a turn of a path whose way back runs close to its way
// out it stays on the way out until the hand has come some way back. Seen
// whole, the hand's turn is where it came closest to the path's turn.
#pragma once

#include <cstddef>
#include <vector>

#include "motion_path.h"
#include "status.h"
#include "vec.h"

namespace dragimation {

// More cells than this (events x band) is not fitted: the live arcs stand.
constexpr std::size_t kMaxFitCells = 8000000;
// An event is matched to the rounded copy only where the mean offset from the
// path of the events within kCutEvents of it is over kOnPath: a hand that
// cuts a corner stays off on one side, a shaking one averages out.
constexpr double kOnPath = 2.0;
constexpr std::size_t kCutEvents = 4;

// How far the rounded copy below rounds the path's cusps off, in pixels of
// arc (its smoothing sigma): a length from 0 (no copy) to kMaxFitRounding.
constexpr double kMaxFitRounding = 1e6;
Status check_fit_rounding(double pixels);

// rounded (optional, one point per sample of path, or empty) is the path's
// points smoothed over arc length: an event costs its squared distance to the
// path or to the rounded copy at the same sample, whichever is nearer, so a
// hand that rounds off a cusp is matched where it rounds it (away from cusps
// the copy lies on the path and changes nothing).
//
// cursors[0] is the press, fixed at live[0]; live holds each event's live
// arc length (the band's centre); band is the half-width in arc length.
// Returns one arc length per event: the assignment is non-decreasing, the
// refinement may step back by up to a sample where the hand shook; the live
// arcs when the input does not fit (sizes differ, too many cells, a
// non-finite value).
std::vector<double> fit_arcs(const MotionPath &path, const std::vector<Vec3> &cursors, const std::vector<double> &live, double band,
        const std::vector<Vec3> &rounded = {});

} // namespace dragimation
