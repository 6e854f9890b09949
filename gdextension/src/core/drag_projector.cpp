#include "drag_projector.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dragimation {

namespace {

// The u in [lo, 1] minimising |p - (a + u d)|^2 + w (c + u L)^2, a quadratic.
// dd: |d|^2, dpa: d . (p - a).
inline double solve_on_segment(double dd, double dpa, double lo, double w, double c, double len) {
	const double denom = dd + w * len * len;
	if (!(denom > 0.0)) {
		return lo;
	}
	const double u = (dpa - w * len * c) / denom;
	// Coordinates near the limits of double overflow to inf or NaN here.
	// (std::clamp's result by reference costs a trip through memory here.)
	if (!std::isfinite(u) || u < lo) {
		return lo;
	}
	return u > 1.0 ? 1.0 : u;
}

inline double minimise_on_segment(const Vec3 &p, const Vec3 &a, const Vec3 &d, double lo, double w, double c, double len) {
	return solve_on_segment(dot(d, d), dot(d, p - a), lo, w, c, len);
}

} // namespace

inline Vec3 DragProjector::seg_point(std::size_t seg, double u) const {
	const auto &pts = path_->projection_points();
	return lerp(pts[seg], pts[seg + 1], u);
}

inline double DragProjector::seg_arc(std::size_t seg, double u) const {
	const auto &arcs = path_->arcs();
	return arcs[seg] + (arcs[seg + 1] - arcs[seg]) * u;
}

inline double DragProjector::u_floor(std::size_t seg) const {
	return seg == segment_ ? u_ : 0.0;
}

Status DragProjector::set_k(double k) {
	if (!(k >= 0.0 && k <= kMaxK)) {
		return Status::fail(Code::invalid_argument, "k must be a number from 0 to 1000");
	}
	k_ = k;
	return Status::success();
}

Status DragProjector::set_hysteresis(double h) {
	if (!(h >= 0.0 && h <= kMaxLength)) {
		return Status::fail(Code::invalid_argument, "the hysteresis must be a length from 0 to 1e6");
	}
	hysteresis_ = h;
	return Status::success();
}

Status DragProjector::set_direction_weight(double w) {
	if (!(w >= 0.0 && w <= kMaxLength)) {
		return Status::fail(Code::invalid_argument, "the direction weight must be a length from 0 to 1e6");
	}
	direction_ = w;
	return Status::success();
}

Status DragProjector::begin(Vec3 press, double radius, double start_arc) {
	return start(press, radius, start_arc, false);
}

Status DragProjector::begin_at_time(Vec3 press, double radius, double start_time) {
	return start(press, radius, start_time, true);
}

// begin and begin_at_time: at is an arc length, or a source time when at_is_time.
Status DragProjector::start(Vec3 press, double radius, double at, bool at_is_time) {
	active_ = false;
	if (path_ == nullptr || path_->size() < 2) {
		return Status::fail(Code::no_path, "no motion path to drag along");
	}
	if (!is_finite(press)) {
		return Status::fail(Code::invalid_argument, "the press is not a finite point");
	}
	if (!(radius >= 0.0) || !std::isfinite(radius)) {
		return Status::fail(Code::invalid_argument, "the proximity radius must be a finite number, 0 or more");
	}
	// arc_at_time clamps, so an infinite time must be refused before it.
	if (!std::isfinite(at)) {
		return Status::fail(Code::invalid_argument,
		        at_is_time ? "the start time is not a finite number" : "the start arc length is not a finite number");
	}
	const double start_arc = at_is_time ? path_->arc_at_time(at) : at;
	const double s = std::clamp(start_arc, 0.0, path_->length());
	const std::size_t seg = path_->segment_at(s);
	const auto &arcs = path_->arcs();
	const double span = arcs[seg + 1] - arcs[seg];
	const double u = span > 0.0 ? std::clamp((s - arcs[seg]) / span, 0.0, 1.0) : 0.0;
	segment_ = seg;
	u_ = u;
	arc_ = s;
	trail_ = press;
	trailing_ = true;
	if (length(press - seg_point(seg, u)) > radius) {
		return Status::fail(Code::not_near, "the press was not near the feature");
	}
	active_ = true;
	return Status::success();
}

// D >= k * arc distance, so the scan ends once a segment starts further than
// best_d / k ahead: no later one can win, and the scan's length depends on
// the cursor, not on the path.
inline DragProjector::Scan DragProjector::scan(const Vec3 &p, const Vec3 &heading) const {
	const auto &pts = path_->projection_points();
	const auto &arcs = path_->arcs();
	const std::size_t last = path_->size() - 1;
	const double w = k_ * k_;
	const bool directed = direction_ > 0.0;
	Scan best{segment_, u_, std::numeric_limits<double>::infinity(), 0, 0.0, 0.0};
	std::size_t i = segment_;
	for (; i < last; ++i) {
		const double c = arcs[i] - arc_; // arc distance at u = 0 (negative on the active segment)
		if (k_ > 0.0 && c > 0.0 && w * c * c > best.d2) {
			break;
		}
		const Vec3 a = pts[i];
		const Vec3 d = pts[i + 1] - a;
		const double len = arcs[i + 1] - arcs[i];
		const double dd = dot(d, d);
		const double dpa = dot(d, p - a);
		const double u = solve_on_segment(dd, dpa, i == segment_ ? u_ : 0.0, w, c, len);
		const Vec3 q = lerp(a, pts[i + 1], u);
		const double ds = c + len * u;
		double d2 = dot(p - q, p - q) + w * ds * ds;
		if (directed) {
			const double seg_len = length(d);
			if (seg_len > 0.0) {
				// 0 along the cursor's motion, the weight's square against it.
				const double along = dot(heading, d) / seg_len;
				d2 += direction_ * direction_ * 0.5 * (1.0 - along) * dot(heading, heading);
			}
		}
		if (d2 < best.d2) {
			best.segment = i;
			best.u = u;
			best.d2 = d2;
			best.dd = dd;
			best.dpa = dpa;
		}
	}
	best.scanned = i - segment_;
	return best;
}

inline Projection DragProjector::finish(std::size_t seg, double u, std::size_t scanned) {
	Projection out;
	double s = seg_arc(seg, u);
	if (!std::isfinite(s) || s < arc_) {
		s = arc_;
		seg = segment_;
		u = u_;
	}
	out.moved = s > arc_;
	segment_ = seg;
	u_ = u;
	arc_ = s;
	out.arc = s;
	out.segment = seg;
	out.time = path_->time_near(s, seg);
	out.raw_arc = s;
	out.raw_time = out.time;
	out.segments_scanned = scanned;
	return out;
}

// The unit direction of the cursor's last kDirectionSpan of motion (from the
// trail it pulls along to p), or zero before it has moved that far. Without a
// direction weight nothing reads the trail, so it is not followed; a weight
// set during a drag has it start from the cursor's next position.
inline Vec3 DragProjector::cursor_direction(Vec3 p) {
	if (!(direction_ > 0.0)) {
		trailing_ = false;
		return Vec3{};
	}
	if (!trailing_) {
		trail_ = p;
		trailing_ = true;
	}
	const double d = length(p - trail_);
	if (d > kDirectionSpan) {
		trail_ = p - (p - trail_) * (kDirectionSpan / d);
	}
	if (d < kDirectionSpan) {
		return Vec3{};
	}
	return (p - trail_) * (1.0 / kDirectionSpan);
}

Projection DragProjector::move(Vec3 p) {
	Projection moved = advance(p);
	if (active_ && path_ != nullptr && is_finite(p)) {
		const OnPath raw = raw_projection(p, moved.arc, moved.segment);
		moved.raw_arc = raw.arc;
		moved.raw_time = path_->time_near(raw.arc, raw.segment);
	}
	return moved;
}

double DragProjector::raw_arc(Vec3 p, double active_arc) const {
	if (path_ == nullptr || path_->size() < 2 || !is_finite(p) || !std::isfinite(active_arc)) {
		return active_arc;
	}
	return raw_projection(p, active_arc, path_->segment_at(active_arc)).arc;
}

Projection DragProjector::advance(Vec3 p) {
	if (!active_ || path_ == nullptr || !is_finite(p)) {
		Projection out;
		out.arc = arc_;
		out.segment = segment_;
		if (path_ != nullptr && path_->size() >= 2) {
			out.time = path_->time_at(arc_);
		}
		out.raw_arc = out.arc;
		out.raw_time = out.time;
		return out;
	}
	const auto &pts = path_->projection_points();
	const std::size_t last = path_->size() - 1;

	// Choose the branch: minimise eq. 1 over the path ahead.
	const Vec3 heading = cursor_direction(p);
	const Scan best = scan(p, heading);
	std::size_t scanned = best.scanned;

	// Slide to the Euclidean closest point on that branch: a descent from the
	// chosen point that stops at the first local minimum and never goes back
	// behind the active point.
	std::size_t seg = best.segment;
	// The scan measured the chosen segment (unless every D was NaN).
	double u = best.d2 < std::numeric_limits<double>::infinity()
	                   ? solve_on_segment(best.dd, best.dpa, u_floor(seg), 0.0, 0.0, 0.0)
	                   : minimise_on_segment(p, pts[seg], pts[seg + 1] - pts[seg], u_floor(seg), 0.0, 0.0, 0.0);
	// A segment of no length on the projection points (a repeated sample, or
	// two smoothed onto one) is level ground, not a minimum: its distance
	// compares with its neighbours' by rounding alone. The descent crosses
	// it and goes on if the path beyond leads further down, and stays where
	// it was if not.
	const auto flat = [&](std::size_t i) {
		const Vec3 d = pts[i + 1] - pts[i];
		return dot(d, d) <= kLevel * kLevel;
	};
	// Most often the point is inside its segment and the descent ends here;
	// its distance is only needed to compare with a neighbour's.
	double dist2 = -1.0;
	bool moved = false;
	for (const int direction : {1, -1}) {
		// The walker crosses flat stretches ahead of where the descent stands.
		std::size_t at = seg;
		double at_u = u;
		std::size_t crossed = 0;
		for (;;) {
			std::size_t next;
			if (direction > 0 && (at_u >= 1.0 || flat(at)) && at + 1 < last) {
				next = at + 1;
			} else if (direction < 0 && (at_u <= u_floor(at) || flat(at)) && at > segment_) {
				next = at - 1;
			} else {
				break;
			}
			if (flat(next)) {
				at = next;
				at_u = direction > 0 ? 1.0 : u_floor(next);
				++crossed;
				continue;
			}
			if (dist2 < 0.0) {
				const Vec3 q = seg_point(seg, u);
				dist2 = dot(p - q, p - q);
			}
			const double nu = minimise_on_segment(p, pts[next], pts[next + 1] - pts[next], u_floor(next), 0.0, 0.0, 0.0);
			const Vec3 q = seg_point(next, nu);
			const double nd2 = dot(p - q, p - q);
			if (!(nd2 < dist2)) {
				break;
			}
			seg = at = next;
			u = at_u = nu;
			dist2 = nd2;
			moved = true;
			scanned += crossed + 1;
			crossed = 0;
		}
		if (moved) {
			break;
		}
	}
	return finish(seg, u, scanned);
}

// The Euclidean closest point to p on the path between arc - hysteresis and
// arc (the active point just reached, on segment segment): of the active
// point and each segment's closest point in the window, the nearest; on a
// tie the active point, then the segment first along the path.
//
// A window can be many segments long, but most of them lie too far from p to
// hold the answer: no point of the path lies further from a point j than the
// chord length between them, so a point j at distance d from p rules out
// every point within d - best of chord length of it. Walking back from the
// active point, each point that rules out its segment skips ahead by that
// much; only the segments near p are measured, each as a full scan would.
DragProjector::OnPath DragProjector::raw_projection(Vec3 p, double arc, std::size_t segment) const {
	const auto &pts = path_->projection_points();
	const auto &arcs = path_->arcs();
	const auto &chords = path_->projection_chords();
	const double lo = std::max(0.0, arc - hysteresis_);
	const std::size_t last = path_->segment_near(arc, segment);
	// A finely resampled path would make the window many segments long: an
	// event's cost stays bounded, the window shorter there.
	const std::size_t first = last > kRawSegments ? last - kRawSegments : 0;
	OnPath best{arc, last};
	// The active point as the projector sees it: on the projection points,
	// which with smoothing lie off the path's own points.
	const double last_span = arcs[last + 1] - arcs[last];
	const Vec3 at = lerp(pts[last], pts[last + 1], last_span > 0.0 ? std::clamp((arc - arcs[last]) / last_span, 0.0, 1.0) : 0.0);
	double best_d2 = dot(p - at, p - at);
	bool best_is_active = true;
	double best_distance = std::sqrt(best_d2);
	// Distances are rounded, so a point is ruled out only by a clear margin.
	const double slack = 1e-9 * (1.0 + std::abs(p.x) + std::abs(p.y) + std::abs(p.z) + chords[last + 1]);
	const auto measure = [&](std::size_t i) {
		const double span = arcs[i + 1] - arcs[i];
		if (!(span > 0.0)) {
			return;
		}
		const double u_lo = std::clamp((lo - arcs[i]) / span, 0.0, 1.0);
		const double u_hi = std::clamp((arc - arcs[i]) / span, 0.0, 1.0);
		const Vec3 a = pts[i];
		const Vec3 d = pts[i + 1] - a;
		double u = minimise_on_segment(p, a, d, u_lo, 0.0, 0.0, 0.0);
		u = std::min(u, u_hi);
		const Vec3 q = lerp(a, pts[i + 1], u);
		const double d2 = dot(p - q, p - q);
		// Walking backwards, an equal distance is a segment earlier along the path.
		if (d2 < best_d2 || (d2 == best_d2 && !best_is_active)) {
			best_d2 = d2;
			best = {arcs[i] + span * u, i};
			best_is_active = false;
			best_distance = std::sqrt(d2);
		}
	};
	measure(last);
	// Everything from point j on is settled; segment j - 1 is in the window
	// while it ends past lo (and is no more than kRawSegments back).
	std::size_t j = last;
	while (j > first && arcs[j] > lo) {
		const double reach = length(p - pts[j]) - best_distance - slack;
		if (!(reach >= chords[j] - chords[j - 1])) {
			measure(j - 1);
			--j;
			continue;
		}
		// Every segment starting within reach of j is ruled out: skip to
		// the first point that far back (doubling steps, then halving).
		const double edge = chords[j] - reach;
		std::size_t near = j - 1; // chords[near] >= edge
		std::size_t step = 1;
		while (step <= near - first && chords[near - step] >= edge) {
			near -= step;
			step *= 2;
		}
		std::size_t far = near >= first + step ? near - step : first; // chords[far] < edge, or far == first
		while (far + 1 < near) {
			const std::size_t mid = far + (near - far) / 2;
			if (chords[mid] >= edge) {
				near = mid;
			} else {
				far = mid;
			}
		}
		if (chords[far] >= edge) {
			near = far;
		}
		j = near;
	}
	return best;
}

} // namespace dragimation
