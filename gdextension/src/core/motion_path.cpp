#include "motion_path.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dragimation {

Status MotionPath::build(const std::vector<double> &times, const std::vector<Vec3> &points, double spacing, double sigma) {
	if (times.size() != points.size()) {
		return Status::fail(Code::invalid_argument, "times and positions differ in count");
	}
	if (times.size() < 2) {
		return Status::fail(Code::too_few, "a motion path needs at least two samples");
	}
	if (!(spacing > 0.0) || !std::isfinite(spacing)) {
		return Status::fail(Code::invalid_argument, "path spacing must be a positive number");
	}
	if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
		return Status::fail(Code::invalid_argument, "smoothing sigma must be zero or positive");
	}
	std::vector<double> cumulative(times.size(), 0.0);
	for (std::size_t i = 0; i < times.size(); ++i) {
		if (!std::isfinite(times[i]) || !is_finite(points[i])) {
			return Status::fail(Code::not_finite, "sample " + std::to_string(i) + " is not a finite number");
		}
		if (i > 0) {
			if (times[i] < times[i - 1]) {
				return Status::fail(Code::unsorted, "sample times go backwards at sample " + std::to_string(i));
			}
			cumulative[i] = cumulative[i - 1] + dragimation::length(points[i] - points[i - 1]);
		}
	}
	const double total = cumulative.back();
	if (!(total > 0.0) || !std::isfinite(total)) {
		return Status::fail(Code::zero_length, "the feature does not move in this animation (its motion path has zero length)");
	}

	const double count_d = std::ceil(total / spacing - 1e-9);
	if (!(count_d <= static_cast<double>(kMaxSamples))) {
		return Status::fail(Code::invalid_argument,
		        "the path spacing is too fine for a path this long (over " + std::to_string(kMaxSamples) + " samples)");
	}
	const std::size_t intervals = std::max<std::size_t>(1, static_cast<std::size_t>(count_d));
	const double step = total / static_cast<double>(intervals);
	arcs_.clear();
	times_.clear();
	points_.clear();
	smoothed_.clear();
	arcs_.reserve(intervals + 1);
	times_.reserve(intervals + 1);
	points_.reserve(intervals + 1);

	std::size_t seg = 0;
	std::size_t next_input = 1;
	double previous_s = 0.0;
	for (std::size_t j = 0; j <= intervals; ++j) {
		const double s = (j == intervals) ? total : step * static_cast<double>(j);
		// Where the feature moves slowly, several input samples fall inside one
		// spacing; keep them, or the timing inside that spacing (a slow-down, a
		// near stop) would be flattened to a straight line.
		std::size_t first = next_input;
		while (next_input + 1 < cumulative.size() && cumulative[next_input] < s) {
			++next_input;
		}
		if (j > 0 && next_input - first >= 2) {
			for (std::size_t k = first; k < next_input; ++k) {
				if (cumulative[k] > previous_s) {
					arcs_.push_back(cumulative[k]);
					times_.push_back(times[k]);
					points_.push_back(points[k]);
				}
			}
		}
		// The first input segment that reaches s, so a standing pose (a run of
		// zero-length segments) takes the time the feature arrived there.
		while (seg + 2 < cumulative.size() && cumulative[seg + 1] < s) {
			++seg;
		}
		const double a = cumulative[seg];
		const double b = cumulative[seg + 1];
		const double u = (b > a) ? std::clamp((s - a) / (b - a), 0.0, 1.0) : 0.0;
		arcs_.push_back(s);
		// t0 + (t1 - t0) can round above t1: a time the feature never had.
		const double t0 = times[seg];
		const double t1 = times[seg + 1];
		times_.push_back(std::min(t0 + (t1 - t0) * u, t1));
		points_.push_back(lerp(points[seg], points[seg + 1], u));
		previous_s = s;
	}
	// Interpolation rounding must not break the non-decreasing time order.
	for (std::size_t j = 1; j < times_.size(); ++j) {
		times_[j] = std::max(times_[j], times_[j - 1]);
	}
	if (sigma > 0.0) {
		smooth(sigma);
	}
	measure_chords();
	return Status::success();
}

Status MotionPath::smoothed_copy(double sigma, MotionPath *out) const {
	if (!(sigma >= 0.0) || !std::isfinite(sigma)) {
		return Status::fail(Code::invalid_argument, "smoothing sigma must be zero or positive");
	}
	if (arcs_.size() < 2) {
		return Status::fail(Code::too_few, "a motion path needs at least two samples");
	}
	MotionPath copy;
	copy.arcs_ = arcs_;
	copy.times_ = times_;
	copy.points_ = points_;
	if (sigma > 0.0) {
		copy.smooth(sigma);
	}
	copy.measure_chords();
	*out = std::move(copy);
	return Status::success();
}

namespace {

// One box pass of half-width reach over arc length: each inner sample becomes
// the mean of the samples within a symmetric window around it, shrunk near
// the ends so they do not pull the path inward. Both window edges only move
// forward (each is a max/min of non-decreasing functions of arc), so a
// running sum makes the pass linear in the samples whatever the reach.
void box_pass(const std::vector<double> &arcs, const std::vector<Vec3> &in, double reach, std::vector<Vec3> *out) {
	const std::size_t n = arcs.size();
	// Sums relative to the first point keep precision on far-off coordinates.
	const Vec3 origin = in.front();
	(*out)[0] = in[0];
	(*out)[n - 1] = in[n - 1];
	std::size_t lo = 0;
	std::size_t hi = 0; // the window is [lo, hi)
	Vec3 sum{};
	for (std::size_t i = 1; i + 1 < n; ++i) {
		const double room = std::min({reach, arcs[i] - arcs.front(), arcs.back() - arcs[i]});
		while (hi < n && arcs[hi] - arcs[i] <= room) {
			sum = sum + (in[hi] - origin);
			++hi;
		}
		while (lo < i && arcs[i] - arcs[lo] > room) {
			sum = sum - (in[lo] - origin);
			++lo;
		}
		(*out)[i] = origin + sum * (1.0 / static_cast<double>(hi - lo));
	}
}

} // namespace

void MotionPath::smooth(double sigma) {
	// Three box passes of half-width sigma make a kernel of standard deviation
	// sigma reaching 3 sigma, close to a Gaussian, in time linear in the
	// samples for any sigma (a direct Gaussian costs samples x kernel width).
	// Ends keep their place so the drag still starts and stops on the feature.
	if (size() < 3) {
		return;
	}
	std::vector<Vec3> scratch(points_.size());
	smoothed_.assign(points_.size(), Vec3{});
	box_pass(arcs_, points_, sigma, &scratch);
	box_pass(arcs_, scratch, sigma, &smoothed_);
	box_pass(arcs_, smoothed_, sigma, &scratch);
	smoothed_.swap(scratch);
	for (const Vec3 &p : smoothed_) {
		if (!is_finite(p)) {
			// Coordinates this large overflow when summed: project unsmoothed.
			smoothed_.clear();
			return;
		}
	}
}

void MotionPath::measure_chords() {
	const std::vector<Vec3> &pts = projection_points();
	chords_.assign(pts.size(), 0.0);
	for (std::size_t i = 1; i < pts.size(); ++i) {
		chords_[i] = chords_[i - 1] + dragimation::length(pts[i] - pts[i - 1]);
	}
}

std::size_t MotionPath::segment_at(double s) const {
	if (arcs_.size() < 2) {
		return 0;
	}
	auto it = std::upper_bound(arcs_.begin(), arcs_.end(), s);
	std::size_t i = (it == arcs_.begin()) ? 0 : static_cast<std::size_t>(it - arcs_.begin()) - 1;
	return std::min(i, arcs_.size() - 2);
}

std::size_t MotionPath::segment_search(double s, std::size_t hint) const {
	const std::size_t n = arcs_.size();
	if (n < 2 || std::isnan(s)) {
		return segment_at(s);
	}
	// Bracket the first arc beyond s by doubling steps from the hint, then
	// search the bracket: the answer is segment_at's, only found sooner.
	const std::size_t h = std::min(hint, n - 1);
	std::size_t from = 0;
	std::size_t to = n;
	if (arcs_[h] <= s) {
		std::size_t below = h;
		std::size_t step = 1;
		while (step < n - below && arcs_[below + step] <= s) {
			below += step;
			step *= 2;
		}
		from = below + 1;
		to = std::min(n, below + step);
	} else {
		std::size_t above = h;
		std::size_t step = 1;
		while (step <= above && arcs_[above - step] > s) {
			above -= step;
			step *= 2;
		}
		from = above >= step ? above - step : 0;
		to = above;
	}
	auto it = std::upper_bound(arcs_.begin() + static_cast<std::ptrdiff_t>(from), arcs_.begin() + static_cast<std::ptrdiff_t>(to), s);
	const std::size_t first_above = static_cast<std::size_t>(it - arcs_.begin());
	const std::size_t i = first_above == 0 ? 0 : first_above - 1;
	return std::min(i, n - 2);
}

Vec3 MotionPath::point_in(std::size_t i, double s) const {
	const double a = arcs_[i];
	const double b = arcs_[i + 1];
	const double u = (b > a) ? std::clamp((s - a) / (b - a), 0.0, 1.0) : 0.0;
	return lerp(points_[i], points_[i + 1], u);
}

double MotionPath::time_in(std::size_t i, double s) const {
	const double a = arcs_[i];
	const double b = arcs_[i + 1];
	const double u = (b > a) ? std::clamp((s - a) / (b - a), 0.0, 1.0) : 0.0;
	const double t1 = times_[i + 1];
	return std::min(times_[i] + (t1 - times_[i]) * u, t1);
}

Vec3 MotionPath::point_at(double s) const {
	if (std::isnan(s)) {
		return {s, s, s};
	}
	if (arcs_.empty()) {
		return {};
	}
	return point_in(segment_at(s), s);
}

double MotionPath::time_at(double s) const {
	if (std::isnan(s)) {
		return s;
	}
	if (arcs_.empty()) {
		return 0.0;
	}
	return time_in(segment_at(s), s);
}

Vec3 MotionPath::point_near(double s, std::size_t hint) const {
	if (std::isnan(s)) {
		return {s, s, s};
	}
	if (arcs_.empty()) {
		return {};
	}
	return point_in(segment_near(s, hint), s);
}

double MotionPath::time_near(double s, std::size_t hint) const {
	if (std::isnan(s)) {
		return s;
	}
	if (arcs_.empty()) {
		return 0.0;
	}
	return time_in(segment_near(s, hint), s);
}

double MotionPath::arc_at_time(double t) const {
	if (std::isnan(t)) {
		return t; // no sample holds NaN: searching for one would read before the start
	}
	if (arcs_.empty()) {
		return 0.0;
	}
	if (t <= times_.front()) {
		return 0.0;
	}
	if (t >= times_.back()) {
		// The first arc at which the end time is reached (a final hold has no length).
		auto first = std::lower_bound(times_.begin(), times_.end(), times_.back());
		return arcs_[static_cast<std::size_t>(first - times_.begin())];
	}
	auto it = std::lower_bound(times_.begin(), times_.end(), t);
	const std::size_t j = static_cast<std::size_t>(it - times_.begin());
	if (times_[j] == t) {
		return arcs_[j];
	}
	const double ta = times_[j - 1];
	const double tb = times_[j];
	const double u = (tb > ta) ? (t - ta) / (tb - ta) : 0.0;
	return arcs_[j - 1] + (arcs_[j] - arcs_[j - 1]) * u;
}

} // namespace dragimation
