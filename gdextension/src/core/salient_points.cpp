#include "salient_points.h"

#include <algorithm>
#include <cmath>

namespace dragimation {

namespace {

// The turning points of one coordinate, by hysteresis: a candidate extreme
// is confirmed once the value retreats from it by the threshold.
void axis_extrema(const std::vector<Vec3> &points, bool use_x, double threshold, std::vector<std::size_t> *out) {
	const std::size_t n = points.size();
	auto v = [&](std::size_t i) { return use_x ? points[i].x : points[i].y; };
	int dir = 0; // +1 climbing to a maximum, -1 descending to a minimum
	std::size_t hi = 0;
	std::size_t lo = 0;
	std::size_t first = 0; // the candidate's plateau
	std::size_t last = 0;
	for (std::size_t i = 1; i < n; ++i) {
		const double value = v(i);
		if (dir == 0) {
			if (value > v(hi)) {
				hi = i;
			}
			if (value < v(lo)) {
				lo = i;
			}
			if (v(hi) - v(lo) >= threshold) {
				// The start itself is the other side's extreme: not salient.
				dir = lo < hi ? 1 : -1;
				first = last = (dir > 0) ? hi : lo;
			}
			continue;
		}
		const double cand = v(first);
		const double toward = dir > 0 ? value - cand : cand - value;
		if (toward > 0.0) {
			first = last = i;
		} else if (toward == 0.0 && last + 1 == i) {
			last = i;
		} else if (-toward >= threshold) {
			out->push_back(first + (last - first) / 2);
			dir = -dir;
			first = last = i;
		}
	}
}

} // namespace

std::vector<double> arc_lengths_2d(const std::vector<Vec3> &points) {
	std::vector<double> arcs(points.size(), 0.0);
	for (std::size_t i = 1; i < points.size(); ++i) {
		arcs[i] = arcs[i - 1] + std::hypot(points[i].x - points[i - 1].x, points[i].y - points[i - 1].y);
	}
	return arcs;
}

Status salient_points(const std::vector<Vec3> &points, double threshold, std::vector<std::size_t> *out) {
	if (!(threshold >= 0.0) || !std::isfinite(threshold)) {
		return Status::fail(Code::invalid_argument, "the salient point threshold must be a finite number, 0 or more");
	}
	std::vector<std::size_t> found;
	if (points.size() < 3) {
		out->clear();
		return Status::success();
	}
	// A zero threshold would count every wobble of float noise.
	const double t = std::max(threshold, 1e-9);
	axis_extrema(points, true, t, &found);
	axis_extrema(points, false, t, &found);
	std::sort(found.begin(), found.end());
	found.erase(std::unique(found.begin(), found.end()), found.end());

	const std::vector<double> arcs = arc_lengths_2d(points);
	std::vector<std::size_t> merged;
	std::size_t group_start = 0;
	for (std::size_t i = 0; i < found.size(); ++i) {
		const bool ends_group = i + 1 == found.size() || arcs[found[i + 1]] - arcs[found[group_start]] >= t;
		if (ends_group) {
			merged.push_back(found[group_start] + (found[i] - found[group_start]) / 2);
			group_start = i + 1;
		}
	}
	const std::size_t n = points.size();
	merged.erase(std::remove_if(merged.begin(), merged.end(), [n](std::size_t i) { return i == 0 || i + 1 >= n; }), merged.end());
	*out = std::move(merged);
	return Status::success();
}

} // namespace dragimation
