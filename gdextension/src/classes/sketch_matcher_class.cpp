#include "sketch_matcher_class.h"

#include "../core/salient_points.h"
#include "../core/sketch_match.h"
#include "motion_path_class.h"

namespace dragimation {

namespace {

// Negative indices cannot come from the core; they become an index the
// core's range check refuses, so the error names the curve.
std::vector<std::size_t> to_indices(const std::vector<std::int32_t> &in) {
	std::vector<std::size_t> out;
	out.reserve(in.size());
	for (std::int32_t i : in) {
		out.push_back(i < 0 ? 0 : static_cast<std::size_t>(i));
	}
	return out;
}

} // namespace

std::vector<std::int32_t> SketchMatcherClass::find_salient_points(const std::vector<gdx::Vector2> &points, double threshold) const {
	std::vector<std::int32_t> out;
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
	std::vector<double> playback;
	const Status s = match_sketch(path, to_indices(path_salient), stroke, to_indices(stroke_salient), &playback);
	error = s.message;
	return playback;
}

void SketchMatcherClass::bind(gdx::ClassBinder<SketchMatcherClass> &b) {
	b.method<&SketchMatcherClass::find_salient_points>("find_salient_points", {"points", "threshold"});
	b.method<&SketchMatcherClass::match>(
	        "match", {"path_times", "path_points", "path_salient", "stroke_times", "stroke_points", "stroke_salient"});
	b.method<&SketchMatcherClass::get_error>("get_error");
}

} // namespace dragimation
