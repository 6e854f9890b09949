// Paths the core tests share: shapes with known arc lengths and timings.
#pragma once

#include <cmath>
#include <vector>

#include "core/motion_path.h"

namespace dragimation::testing {

// A polyline sampled densely in time, each point with its source time.
struct Samples {
	std::vector<double> times;
	std::vector<Vec3> points;
};

// A straight line from (0,0) to (length,0) over [0, duration], at uniform speed.
inline Samples line(double length_px, double duration, int count) {
	Samples s;
	for (int i = 0; i < count; ++i) {
		const double u = static_cast<double>(i) / (count - 1);
		s.times.push_back(u * duration);
		s.points.push_back({u * length_px, 0.0, 0.0});
	}
	return s;
}

// A bouncing ball seen from the side: arcs of a parabola with cusps at the
// floor, moving right; `bounces` arcs over [0, duration].
inline Samples bounces(int bounces_count, double duration, int per_bounce) {
	Samples s;
	const double width = 200.0;
	const double height = 150.0;
	for (int b = 0; b < bounces_count; ++b) {
		for (int i = (b == 0 ? 0 : 1); i <= per_bounce; ++i) {
			const double u = static_cast<double>(i) / per_bounce;
			const double x = (b + u) * width;
			const double y = 300.0 - 4.0 * height * u * (1.0 - u); // screen y grows downward
			s.times.push_back((b + u) * duration / bounces_count);
			s.points.push_back({x, y, 0.0});
		}
	}
	return s;
}

// A figure eight that crosses itself at the centre.
inline Samples figure_eight(double radius, double duration, int count) {
	Samples s;
	for (int i = 0; i < count; ++i) {
		const double u = static_cast<double>(i) / (count - 1);
		const double a = u * 2.0 * M_PI;
		s.times.push_back(u * duration);
		s.points.push_back({radius * std::sin(a), radius * std::sin(a) * std::cos(a), 0.0});
	}
	return s;
}

} // namespace dragimation::testing
