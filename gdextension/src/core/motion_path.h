// A feature's motion path resampled at regular arc-length spacing (paper 4.3):
// the smallest unit of the path is spatial, not a frame.
#pragma once

#include <cstddef>
#include <vector>

#include "status.h"
#include "vec.h"

namespace dragimation {

class MotionPath {
public:
	// More samples than this is a mistake in the spacing, not a path.
	static constexpr std::size_t kMaxSamples = 20000000;

	// Builds from dense (source time, position) samples. Times must be finite
	// and non-decreasing; the path must have non-zero length. spacing > 0 is the
	// arc length between resampled points (the last interval absorbs rounding);
	// sigma >= 0 smooths the positions used for projection (0: no smoothing).
	Status build(const std::vector<double> &times, const std::vector<Vec3> &points, double spacing, double sigma);

	// Into out: this path's samples with their projection points smoothed by
	// sigma instead, bit for bit what build would make from the same input
	// with that sigma, without resampling it again. Refuses a sigma that is
	// not zero or positive, or a path not built (out untouched).
	Status smoothed_copy(double sigma, MotionPath *out) const;

	bool empty() const { return arcs_.empty(); }
	std::size_t size() const { return arcs_.size(); }
	double length() const { return arcs_.empty() ? 0.0 : arcs_.back(); }
	double start_time() const { return times_.empty() ? 0.0 : times_.front(); }
	double end_time() const { return times_.empty() ? 0.0 : times_.back(); }

	const std::vector<double> &arcs() const { return arcs_; }
	const std::vector<double> &times() const { return times_; }
	const std::vector<Vec3> &points() const { return points_; }
	// The positions the projector searches: smoothed when sigma > 0.
	const std::vector<Vec3> &projection_points() const { return smoothed_.empty() ? points_ : smoothed_; }
	// The straight-line length along the projection points up to each one: no
	// two points of the projected path lie further apart than the difference.
	const std::vector<double> &projection_chords() const { return chords_; }

	// Index i of the interval [arcs[i], arcs[i+1]] holding arc length s (clamped).
	std::size_t segment_at(double s) const;
	// The same index, searched outward from segment hint: a drag asks about
	// arc lengths near the last one, which this finds in time logarithmic in
	// how far they lie from it rather than in the path's length.
	std::size_t segment_near(double s, std::size_t hint) const {
		// Most often s is still on the hint's segment.
		if (hint + 1 < arcs_.size() && arcs_[hint] <= s && s < arcs_[hint + 1]) {
			return hint;
		}
		return segment_search(s, hint);
	}
	Vec3 point_at(double s) const;
	double time_at(double s) const;
	// point_at and time_at, bit for bit, with the segment found from hint.
	Vec3 point_near(double s, std::size_t hint) const;
	double time_near(double s, std::size_t hint) const;
	// The first arc length at which the path reaches source time t (clamped).
	// NaN in gives NaN out, here and in point_at and time_at.
	double arc_at_time(double t) const;

private:
	void smooth(double sigma);
	void measure_chords();
	std::size_t segment_search(double s, std::size_t hint) const;
	Vec3 point_in(std::size_t i, double s) const;
	double time_in(std::size_t i, double s) const;

	std::vector<double> arcs_;
	std::vector<double> times_;
	std::vector<Vec3> points_;
	std::vector<Vec3> smoothed_;
	std::vector<double> chords_;
};

} // namespace dragimation
