// Salient points of a 2D curve for Sketching (Terra & Metoyer, paper 4.1):
// local minima and maxima in x and in y, kept only when prominent.
#pragma once

#include <cstddef>
#include <vector>

#include "status.h"
#include "vec.h"

namespace dragimation {

// Indices (strictly increasing, never the first or last point) of the
// curve's local extrema in x and in y. An extremum counts when the curve,
// along that axis, is at least `threshold` away from it on both sides before
// it turns again: a jittery pen or a sampled path makes tiny extrema that
// would otherwise cut the curves into segments the other curve lacks. On a
// flat top the middle of the plateau is taken. An x and a y extremum closer
// than `threshold` in arc length are one corner and give one point. A
// threshold that is not a finite number, 0 or more, is refused (out untouched).
Status salient_points(const std::vector<Vec3> &points, double threshold, std::vector<std::size_t> *out);

// Cumulative arc length of a polyline (z ignored: curves are on screen).
std::vector<double> arc_lengths_2d(const std::vector<Vec3> &points);

} // namespace dragimation
