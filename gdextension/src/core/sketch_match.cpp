#include "sketch_match.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "salient_points.h"

namespace dragimation {

namespace {

Status check_curve(const TimedCurve &c, const char *name) {
	if (c.times.size() != c.points.size()) {
		return Status::fail(Code::invalid_argument, std::string("the ") + name + " has a different number of times and points");
	}
	if (c.points.size() < 2) {
		return Status::fail(Code::too_few, std::string("the ") + name + " needs at least two points");
	}
	for (std::size_t i = 0; i < c.points.size(); ++i) {
		if (!std::isfinite(c.times[i]) || !is_finite(c.points[i])) {
			return Status::fail(Code::not_finite, std::string("the ") + name + " has a point that is not a number");
		}
		if (i > 0 && c.times[i] < c.times[i - 1]) {
			return Status::fail(Code::unsorted, std::string("the ") + name + "'s times go back");
		}
	}
	return Status::success();
}

Status check_salient(const std::vector<std::size_t> &salient, std::size_t n, const char *name) {
	for (std::size_t i = 0; i < salient.size(); ++i) {
		if (salient[i] == 0 || salient[i] + 1 >= n) {
			return Status::fail(Code::invalid_argument, std::string("a salient point of the ") + name + " is at its end or outside it");
		}
		if (i > 0 && salient[i] <= salient[i - 1]) {
			return Status::fail(Code::unsorted, std::string("the salient points of the ") + name + " are not in order along it");
		}
	}
	return Status::success();
}

// Segment boundaries: the ends of the curve around its salient points.
std::vector<std::size_t> boundaries(const std::vector<std::size_t> &salient, std::size_t n) {
	std::vector<std::size_t> b;
	b.reserve(salient.size() + 2);
	b.push_back(0);
	b.insert(b.end(), salient.begin(), salient.end());
	b.push_back(n - 1);
	return b;
}

// The stroke's time at arc length s (its arcs are non-decreasing).
double time_at_arc(const std::vector<double> &arcs, const std::vector<double> &times, std::size_t lo, std::size_t hi, double s) {
	auto it = std::upper_bound(arcs.begin() + lo, arcs.begin() + hi + 1, s);
	std::size_t j = static_cast<std::size_t>(it - arcs.begin());
	if (j <= lo) {
		return times[lo];
	}
	if (j > hi) {
		return times[hi];
	}
	const double span = arcs[j] - arcs[j - 1];
	const double u = span > 0.0 ? (s - arcs[j - 1]) / span : 0.0;
	return times[j - 1] + (times[j] - times[j - 1]) * u;
}

} // namespace

Status salient_indices(const std::vector<std::int32_t> &in, std::vector<std::size_t> *out) {
	std::vector<std::size_t> indices;
	indices.reserve(in.size());
	for (const std::int32_t i : in) {
		if (i < 0) {
			return Status::fail(Code::invalid_argument, "a salient point index is negative");
		}
		indices.push_back(static_cast<std::size_t>(i));
	}
	*out = std::move(indices);
	return Status::success();
}

Status match_sketch(const TimedCurve &path, const std::vector<std::size_t> &path_salient, const TimedCurve &stroke,
        const std::vector<std::size_t> &stroke_salient, std::vector<double> *playback) {
	Status s = check_curve(path, "motion path");
	if (s.ok()) {
		s = check_curve(stroke, "stroke");
	}
	if (s.ok()) {
		s = check_salient(path_salient, path.points.size(), "motion path");
	}
	if (s.ok()) {
		s = check_salient(stroke_salient, stroke.points.size(), "stroke");
	}
	if (!s.ok()) {
		return s;
	}
	if (path_salient.size() != stroke_salient.size()) {
		return Status::fail(Code::invalid_argument, "the motion path has " + std::to_string(path_salient.size()) +
		                                                    " salient points and the stroke has " + std::to_string(stroke_salient.size()));
	}
	const std::vector<double> path_arcs = arc_lengths_2d(path.points);
	const std::vector<double> stroke_arcs = arc_lengths_2d(stroke.points);
	const std::vector<std::size_t> pb = boundaries(path_salient, path.points.size());
	const std::vector<std::size_t> sb = boundaries(stroke_salient, stroke.points.size());

	std::vector<double> out(path.points.size(), 0.0);
	for (std::size_t seg = 0; seg + 1 < pb.size(); ++seg) {
		const std::size_t a = pb[seg];
		const std::size_t b = pb[seg + 1];
		const double path_span = path_arcs[b] - path_arcs[a];
		const double time_span = path.times[b] - path.times[a];
		const double s0 = stroke_arcs[sb[seg]];
		const double stroke_span = stroke_arcs[sb[seg + 1]] - s0;
		for (std::size_t i = a; i <= b; ++i) {
			// A segment the feature stands still in has only time to go by.
			double u = 0.0;
			if (path_span > 0.0) {
				u = (path_arcs[i] - path_arcs[a]) / path_span;
			} else if (time_span > 0.0) {
				u = (path.times[i] - path.times[a]) / time_span;
			}
			if (stroke_span > 0.0) {
				out[i] = time_at_arc(stroke_arcs, stroke.times, sb[seg], sb[seg + 1], s0 + u * stroke_span);
			} else {
				out[i] = stroke.times[sb[seg]] + u * (stroke.times[sb[seg + 1]] - stroke.times[sb[seg]]);
			}
		}
	}
	*playback = std::move(out);
	return Status::success();
}

} // namespace dragimation
