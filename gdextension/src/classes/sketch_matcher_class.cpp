#include "sketch_matcher_class.h"

#include "../core/salient_points.h"
#include "../core/sketch_match.h"
#include "motion_path_class.h"

namespace dragimation {

std::vector<std::int32_t> SketchMatcherClass::find_salient_points(const std::vector<gdx::Vector2> &points, double threshold) {
	std::vector<std::size_t> found;
	std::vector<std::int32_t> out;
	if (report(salient_points(from_godot(points), threshold, &found)) == kOk) {
		out.assign(found.begin(), found.end());
	}
	return out;
}

std::vector<double> SketchMatcherClass::match(const std::vector<double> &path_times, const std::vector<gdx::Vector2> &path_points,
        const std::vector<std::int32_t> &path_salient, const std::vector<double> &stroke_times,
        const std::vector<gdx::Vector2> &stroke_points, const std::vector<std::int32_t> &stroke_salient) {
	std::vector<std::size_t> path_indices;
	std::vector<std::size_t> stroke_indices;
	Status s = salient_indices(path_salient, &path_indices);
	if (s.ok()) {
		s = salient_indices(stroke_salient, &stroke_indices);
	}
	std::vector<double> playback;
	if (s.ok()) {
		s = match_sketch(
		        {path_times, from_godot(path_points)}, path_indices, {stroke_times, from_godot(stroke_points)}, stroke_indices, &playback);
	}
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
