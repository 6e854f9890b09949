#include "sketch_matcher_class.h"

#include <cmath>

#include "../core/salient_points.h"
#include "../core/sketch_match.h"
#include "motion_path_class.h"

namespace dragimation {

namespace {

// False when an index is negative (no curve has such a point).
bool to_indices(const std::vector<std::int32_t> &in, std::vector<std::size_t> *out) {
	out->reserve(in.size());
	for (std::int32_t i : in) {
		if (i < 0) {
			return false;
		}
		out->push_back(static_cast<std::size_t>(i));
	}
	return true;
}

} // namespace

std::vector<std::int32_t> SketchMatcherClass::find_salient_points(const std::vector<gdx::Vector2> &points, double threshold) {
	std::vector<std::int32_t> out;
	if (!(threshold >= 0.0) || !std::isfinite(threshold)) {
		fail(kErrInvalidParameter, "the salient point threshold must be a finite number, 0 or more");
		return out;
	}
	for (std::size_t i : salient_points(from_godot(points), threshold)) {
		out.push_back(static_cast<std::int32_t>(i));
	}
	return out;
}

std::vector<double> SketchMatcherClass::match(const std::vector<double> &path_times, const std::vector<gdx::Vector2> &path_points,
        const std::vector<std::int32_t> &path_salient, const std::vector<double> &stroke_times,
        const std::vector<gdx::Vector2> &stroke_points, const std::vector<std::int32_t> &stroke_salient) {
	const TimedCurve path{path_times, from_godot(path_points)};
	const TimedCurve stroke{stroke_times, from_godot(stroke_points)};
	std::vector<std::size_t> path_indices;
	std::vector<std::size_t> stroke_indices;
	std::vector<double> playback;
	if (!to_indices(path_salient, &path_indices) || !to_indices(stroke_salient, &stroke_indices)) {
		fail(kErrInvalidParameter, "a salient point index is negative");
		return playback;
	}
	const Status s = match_sketch(path, path_indices, stroke, stroke_indices, &playback);
	report(s);
	return s.ok() ? playback : std::vector<double>{};
}

void SketchMatcherClass::bind(gdx::ClassBinder<SketchMatcherClass> &b) {
	b.method<&SketchMatcherClass::find_salient_points>("find_salient_points", {"points", "threshold"});
	b.method<&SketchMatcherClass::match>(
	        "match", {"path_times", "path_points", "path_salient", "stroke_times", "stroke_points", "stroke_salient"});
	b.message_getter<&SketchMatcherClass::get_error_message>("get_error_message");
}

} // namespace dragimation
