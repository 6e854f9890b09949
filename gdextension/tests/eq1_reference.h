// Eq. 1 of the paper and nothing more, for the benchmark and the tests only
// (it is not in the library): the active point moves to the minimum of
// D^2 = |p - x(s)|^2 + (k (s - s_active))^2 over the path ahead of it, found
// either by scanning every segment ahead, or by the plain scan that stops
// once the arc term alone exceeds the best D^2 found. The projector's own
// additions (the slide to the Euclidean closest point, the cursor's
// direction, the raw projection) are measured against the plain scan.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "core/motion_path.h"

namespace dragimation::testing {

class Eq1Reference {
public:
	Eq1Reference(const MotionPath *path, double k) : path_(path), k_(k) {}

	// Puts the active point at arc length arc.
	void begin(double arc) {
		const auto &arcs = path_->arcs();
		arc_ = std::clamp(arc, 0.0, path_->length());
		segment_ = path_->segment_at(arc_);
		const double span = arcs[segment_ + 1] - arcs[segment_];
		u_ = span > 0.0 ? std::clamp((arc_ - arcs[segment_]) / span, 0.0, 1.0) : 0.0;
	}

	// Moves the active point for a cursor at p; returns its source time.
	// early_stop: the plain scan; otherwise every segment ahead is scanned.
	[[gnu::noinline]] double move(Vec3 p, bool early_stop) {
		const auto &pts = path_->projection_points();
		const auto &arcs = path_->arcs();
		const std::size_t last = path_->size() - 1;
		const double w = k_ * k_;
		std::size_t best_segment = segment_;
		double best_u = u_;
		double best_d2 = std::numeric_limits<double>::infinity();
		for (std::size_t i = segment_; i < last; ++i) {
			const double c = arcs[i] - arc_;
			if (early_stop && k_ > 0.0 && c > 0.0 && w * c * c > best_d2) {
				break;
			}
			const Vec3 a = pts[i];
			const Vec3 d = pts[i + 1] - a;
			const double len = arcs[i + 1] - arcs[i];
			const double lo = i == segment_ ? u_ : 0.0;
			const double denom = dot(d, d) + w * len * len;
			double u = lo;
			if (denom > 0.0) {
				const double free = (dot(d, p - a) - w * len * c) / denom;
				u = !std::isfinite(free) || free < lo ? lo : (free > 1.0 ? 1.0 : free);
			}
			const Vec3 q = lerp(a, pts[i + 1], u);
			const double ds = c + len * u;
			const double d2 = dot(p - q, p - q) + w * ds * ds;
			if (d2 < best_d2) {
				best_d2 = d2;
				best_segment = i;
				best_u = u;
			}
		}
		const double s = arcs[best_segment] + (arcs[best_segment + 1] - arcs[best_segment]) * best_u;
		if (std::isfinite(s) && s >= arc_) {
			arc_ = s;
			segment_ = best_segment;
			u_ = best_u;
		}
		return path_->time_near(arc_, segment_);
	}

	double arc() const { return arc_; }

private:
	const MotionPath *path_;
	double k_;
	double arc_ = 0.0;
	std::size_t segment_ = 0;
	double u_ = 0.0;
};

} // namespace dragimation::testing
