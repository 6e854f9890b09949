// Projects a dragged cursor onto a motion path (paper 4.3, eq. 1).
//
// Eq. 1 adds k times the arc distance from the active point to the Euclidean
// distance, which keeps the drag on its branch where the path crosses or
// folds. Minimising D itself also pulls the answer behind the cursor by
// k^2/(1+k^2) of each event's advance, so a perfect performer would lag.
// We therefore use D only to choose the branch, then slide to the Euclidean
// closest point on that branch, never behind the active point: downhill in
// Euclidean distance to the first local minimum, across any segment of no
// length (kLevel) on the way.
//
// Two additions for a real hand. The branch choice also weighs the cursor's
// recent direction against each segment's (a hand turning back before the
// end of a retracing path, or rounding a cusp, is on the branch it now moves
// along). And a raw projection: the Euclidean closest point within a
// hysteresis window behind the active point, which, unlike the forward-only
// active point, is not ratcheted forward by jitter; a performance without the
// whole-drag fit builds its time map from those. It depends only on the
// cursor and the active point it reached, so it can be found after the drag,
// for the events that need it, instead of at every event.
#pragma once

#include <cstddef>

#include <cmath>

#include "motion_path.h"
#include "status.h"
#include "vec.h"

namespace dragimation {

struct Projection {
	bool moved = false; // the active point advanced
	double arc = 0.0;
	double time = 0.0;
	double raw_arc = 0.0; // the closest point within the hysteresis window
	double raw_time = 0.0;
	std::size_t segment = 0;
	std::size_t segments_scanned = 0; // the work this event cost
};

class DragProjector {
public:
	// The path is borrowed: it must outlive the projector's use of it.
	void set_path(const MotionPath *path) { path_ = path; }
	// k is a weight from 0 to kMaxK; anything else is refused and k stays.
	static constexpr double kMaxK = 1000.0;
	Status set_k(double k);
	double k() const { return k_; }
	// How far (arc length) the raw projection may fall behind the active point.
	// A number from 0 to kMaxLength; anything else is refused and it stays.
	static constexpr double kMaxLength = 1e6;
	Status set_hysteresis(double h);
	double hysteresis() const { return hysteresis_; }
	// The weight of the cursor's direction in the branch choice, as a length:
	// a segment running against the cursor's motion costs its square (0: off).
	// A number from 0 to kMaxLength; anything else is refused and it stays.
	// Turned on during a drag, the direction is that of the motion from then.
	Status set_direction_weight(double w);
	double direction_weight() const { return direction_; }

	// Starts a drag at the active arc length start_arc when the press lies
	// within radius of the path's point there; otherwise no drag starts and
	// the status says why: no_path without a path of two samples or more,
	// invalid_argument for a press, radius or arc that is not a finite number
	// (or a negative radius), not_near for a press too far from that point.
	Status begin(Vec3 press, double radius, double start_arc);
	// The same at the path's first arc length reaching source time start_time.
	Status begin_at_time(Vec3 press, double radius, double start_time);
	bool active() const { return active_; }
	void end() { active_ = false; }

	// Moves the active point forward for a cursor at p.
	Projection move(Vec3 p);
	// The same without the raw projection (raw_arc and raw_time are the
	// active point's): what a drag needs at each event.
	Projection advance(Vec3 p);
	// The raw projection move reports for a cursor at p whose active point
	// came to lie at active_arc, with the hysteresis as it is now: a drag can
	// find it for its events later, only if it uses them.
	double raw_arc(Vec3 p, double active_arc) const;

	double active_arc() const { return arc_; }

private:
	struct Scan {
		std::size_t segment;
		double u;
		double d2;
		std::size_t scanned;
		// The chosen segment's |d|^2 and d . (p - a), for the slide.
		double dd;
		double dpa;
	};
	// A point of the path: its arc length and the segment holding it.
	struct OnPath {
		double arc;
		std::size_t segment;
	};
	Status start(Vec3 press, double radius, double at, bool at_is_time);
	Scan scan(const Vec3 &p, const Vec3 &heading) const;
	Projection finish(std::size_t seg, double u, std::size_t scanned);
	Vec3 seg_point(std::size_t seg, double u) const;
	double seg_arc(std::size_t seg, double u) const;
	double u_floor(std::size_t seg) const;
	Vec3 cursor_direction(Vec3 p);
	OnPath raw_projection(Vec3 p, double arc, std::size_t segment) const;

	// The cursor's direction is that of the last kDirectionSpan of its motion.
	static constexpr double kDirectionSpan = 12.0;
	// A segment of the projection points no longer than this is level
	// ground to the slide towards the Euclidean closest point.
	static constexpr double kLevel = 1e-9;
	// At most this many segments of the hysteresis window are searched.
	static constexpr std::size_t kRawSegments = 256;

	const MotionPath *path_ = nullptr;
	double k_ = 0.5;
	double hysteresis_ = 24.0;
	double direction_ = 0.0;
	// A point pulled behind the cursor on a string kDirectionSpan long,
	// while the direction weight is on.
	Vec3 trail_{};
	bool trailing_ = false;
	bool active_ = false;
	double arc_ = 0.0;
	std::size_t segment_ = 0;
	double u_ = 0.0;
};

} // namespace dragimation
