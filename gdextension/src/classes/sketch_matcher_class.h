// DragimationSketchMatcher: salient points and the Sketching match, over
// plain arrays; the performance that owns the curves is GDScript.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "reporting.h"

namespace dragimation {

struct SketchMatcherClass : Reporting {
	std::vector<std::int32_t> find_salient_points(const std::vector<gdx::Vector2> &points, double threshold);
	std::vector<double> match(const std::vector<double> &path_times, const std::vector<gdx::Vector2> &path_points,
	        const std::vector<std::int32_t> &path_salient, const std::vector<double> &stroke_times,
	        const std::vector<gdx::Vector2> &stroke_points, const std::vector<std::int32_t> &stroke_salient);

	static void bind(gdx::ClassBinder<SketchMatcherClass> &b);
};

} // namespace dragimation
