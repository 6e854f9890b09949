#include "drag_projector.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dragimation {

namespace {

// The u in [lo, 1] minimising |p - (a + u d)|^2 + w (c + u L)^2, a quadratic.
double minimise_on_segment(Vec3 p, Vec3 a, Vec3 d, double lo, double w, double c, double len) {
	const double dd = dot(d, d);
	const double denom = dd + w * len * len;
	if (!(denom > 0.0)) {
		return lo;
	}
	const double u = (dot(d, p - a) - w * len * c) / denom;
	// Coordinates near the limits of double overflow to inf or NaN here.
	return std::isfinite(u) ? std::clamp(u, lo, 1.0) : lo;
}

} // namespace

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
	if (length(press - seg_point(seg, u)) > radius) {
		return Status::fail(Code::not_near, "the press was not near the feature");
	}
	active_ = true;
	return Status::success();
}

Vec3 DragProjector::seg_point(std::size_t seg, double u) const {
	const auto &pts = path_->projection_points();
	return lerp(pts[seg], pts[seg + 1], u);
}

double DragProjector::seg_arc(std::size_t seg, double u) const {
	const auto &arcs = path_->arcs();
	return arcs[seg] + (arcs[seg + 1] - arcs[seg]) * u;
}

double DragProjector::u_floor(std::size_t seg) const {
	return seg == segment_ ? u_ : 0.0;
}

Projection DragProjector::move(Vec3 p) {
	Projection out;
	if (!active_ || path_ == nullptr || !is_finite(p)) {
		out.arc = arc_;
		out.segment = segment_;
		if (path_ != nullptr && path_->size() >= 2) {
			out.time = path_->time_at(arc_);
			out.point = seg_point(segment_, u_);
		}
		out.raw_arc = out.arc;
		out.raw_time = out.time;
		return out;
	}
	const auto &pts = path_->projection_points();
	const std::size_t last = path_->size() - 1;

	// Choose the branch: minimise eq. 1 over the path ahead.
	const Vec3 heading = cursor_direction(p);
	const Scan best = scan(p, true, heading);
	std::size_t scanned = best.scanned;

	// Slide to the Euclidean closest point on that branch: a descent from the
	// chosen point that stops at the first local minimum and never goes back
	// behind the active point.
	std::size_t seg = best.segment;
	double u = minimise_on_segment(p, pts[seg], pts[seg + 1] - pts[seg], u_floor(seg), 0.0, 0.0, 0.0);
	double dist2 = dot(p - seg_point(seg, u), p - seg_point(seg, u));
	int direction = 0;
	for (;;) {
		std::size_t next;
		if (u >= 1.0 && seg + 1 < last && direction >= 0) {
			next = seg + 1;
		} else if (u <= u_floor(seg) && seg > segment_ && direction <= 0) {
			next = seg - 1;
		} else {
			break;
		}
		const double nu = minimise_on_segment(p, pts[next], pts[next + 1] - pts[next], u_floor(next), 0.0, 0.0, 0.0);
		const Vec3 q = seg_point(next, nu);
		const double nd2 = dot(p - q, p - q);
		if (!(nd2 < dist2)) {
			break;
		}
		direction = next > seg ? 1 : -1;
		seg = next;
		u = nu;
		dist2 = nd2;
		++scanned;
	}
	Projection moved = finish(seg, u, scanned);
	moved.raw_arc = raw_arc(p, moved.arc);
	moved.raw_time = path_->time_at(moved.raw_arc);
	return moved;
}

Projection DragProjector::move_bruteforce(Vec3 p) {
	if (!active_ || path_ == nullptr || !is_finite(p)) {
		return move(p);
	}
	const Scan best = scan(p, false, Vec3{});
	Projection out = finish(best.segment, best.u, best.scanned);
	out.raw_arc = out.arc;
	out.raw_time = out.time;
	return out;
}

// The unit direction of the cursor's last kDirectionSpan of motion (from the
// trail it pulls along to p), or zero before it has moved that far.
Vec3 DragProjector::cursor_direction(Vec3 p) {
	const double d = length(p - trail_);
	if (d > kDirectionSpan) {
		trail_ = p - (p - trail_) * (kDirectionSpan / d);
	}
	if (!(direction_ > 0.0) || d < kDirectionSpan) {
		return Vec3{};
	}
	return (p - trail_) * (1.0 / kDirectionSpan);
}

// The Euclidean closest point to p on the path between arc - hysteresis and
// arc (the active point just reached).
double DragProjector::raw_arc(Vec3 p, double arc) const {
	const auto &pts = path_->projection_points();
	const auto &arcs = path_->arcs();
	const double lo = std::max(0.0, arc - hysteresis_);
	const std::size_t last = path_->segment_at(arc);
	// A finely resampled path would make the window many segments long: an
	// event's cost stays bounded, the window shorter there.
	const std::size_t first = std::max(path_->segment_at(lo), last > kRawSegments ? last - kRawSegments : 0);
	// The active point as the projector sees it: on the projection points,
	// which with smoothing lie off the path's own points.
	const double last_span = arcs[last + 1] - arcs[last];
	const Vec3 at = lerp(pts[last], pts[last + 1], last_span > 0.0 ? std::clamp((arc - arcs[last]) / last_span, 0.0, 1.0) : 0.0);
	double best_arc = arc;
	double best_d2 = dot(p - at, p - at);
	for (std::size_t i = first; i <= last; ++i) {
		const double span = arcs[i + 1] - arcs[i];
		if (!(span > 0.0)) {
			continue;
		}
		const double u_lo = std::clamp((lo - arcs[i]) / span, 0.0, 1.0);
		const double u_hi = std::clamp((arc - arcs[i]) / span, 0.0, 1.0);
		const Vec3 a = pts[i];
		const Vec3 d = pts[i + 1] - a;
		double u = minimise_on_segment(p, a, d, u_lo, 0.0, 0.0, 0.0);
		u = std::min(u, u_hi);
		const Vec3 q = lerp(a, pts[i + 1], u);
		const double d2 = dot(p - q, p - q);
		if (d2 < best_d2) {
			best_d2 = d2;
			best_arc = arcs[i] + span * u;
		}
	}
	return best_arc;
}

// D >= k * arc distance, so with early_stop the scan ends once a segment
// starts further than best_d / k ahead: no later one can win, and the scan's
// length depends on the cursor, not on the path.
DragProjector::Scan DragProjector::scan(Vec3 p, bool early_stop, Vec3 heading) const {
	const auto &pts = path_->projection_points();
	const auto &arcs = path_->arcs();
	const std::size_t last = path_->size() - 1;
	const double w = k_ * k_;
	Scan best{segment_, u_, std::numeric_limits<double>::infinity(), 0};
	for (std::size_t i = segment_; i < last; ++i) {
		const double c = arcs[i] - arc_; // arc distance at u = 0 (negative on the active segment)
		if (early_stop && k_ > 0.0 && c > 0.0 && w * c * c > best.d2) {
			break;
		}
		++best.scanned;
		const Vec3 a = pts[i];
		const double len = arcs[i + 1] - arcs[i];
		const double u = minimise_on_segment(p, a, pts[i + 1] - a, u_floor(i), w, c, len);
		const Vec3 q = lerp(a, pts[i + 1], u);
		const double ds = c + len * u;
		double d2 = dot(p - q, p - q) + w * ds * ds;
		const double seg_len = direction_ > 0.0 ? length(pts[i + 1] - a) : 0.0;
		if (seg_len > 0.0) {
			// 0 along the cursor's motion, the weight's square against it.
			const double along = dot(heading, pts[i + 1] - a) / seg_len;
			d2 += direction_ * direction_ * 0.5 * (1.0 - along) * dot(heading, heading);
		}
		if (d2 < best.d2) {
			best = {i, u, d2, best.scanned};
		}
	}
	return best;
}

Projection DragProjector::finish(std::size_t seg, double u, std::size_t scanned) {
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
	out.time = path_->time_at(s);
	out.point = seg_point(seg, u);
	out.segments_scanned = scanned;
	return out;
}

} // namespace dragimation
