// DragimationDragProjector: the drag of Dragimation on a screen-space path.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "../core/drag_projector.h"
#include "../core/motion_path.h"
#include "reporting.h"

namespace dragimation {

struct DragProjectorClass : Reporting {
	MotionPath path;
	// The path smoothed by fit_rounding pixels of arc (empty when 0), for the fit.
	MotionPath rounded;
	double fit_rounding = 0.0;
	DragProjector projector;
	// The drag since the last begin: the press and every cursor moved to, and
	// the active arc length each left, for what is worked out at its end.
	std::vector<Vec3> cursors;
	std::vector<double> live_arcs;

	DragProjectorClass() { projector.set_path(&path); }

	std::int64_t set_path_2d(const std::vector<double> &times, const std::vector<gdx::Vector2> &points, double spacing, double sigma);
	// How much the fit rounds the path's cusps off (core/path_fit.h), in
	// pixels of arc; takes effect at the next set_path_2d.
	std::int64_t set_fit_rounding(double pixels);
	double get_fit_rounding() const { return fit_rounding; }
	std::int64_t set_k(double k) { return report(projector.set_k(k)); }
	double get_k() const { return projector.k(); }
	std::int64_t set_hysteresis(double pixels) { return report(projector.set_hysteresis(pixels)); }
	double get_hysteresis() const { return projector.hysteresis(); }
	std::int64_t set_direction_weight(double pixels) { return report(projector.set_direction_weight(pixels)); }
	double get_direction_weight() const { return projector.direction_weight(); }
	std::int64_t begin(gdx::Vector2 press, double radius, double start_time);
	bool is_active() const { return projector.active(); }
	void end() { projector.end(); }
	// Projects and records a cursor motion; the source time to show.
	double move(gdx::Vector2 cursor);
	double get_active_arc() const { return projector.active_arc(); }
	double get_active_time() const { return path.time_at(projector.active_arc()); }
	gdx::Vector2 get_active_point() const;
	std::int64_t get_sample_count() const { return static_cast<std::int64_t>(path.size()); }
	std::vector<gdx::Vector2> get_points_2d() const;
	// The source times the recorded drag reached (core/path_fit.h), band the
	// half-width around each event's live arc length; then smoothed over the
	// events' times by the trend filter of stiffness trend
	// (core/path_fit_trend.h; 0: off).
	std::vector<double> fit_times(double band, const std::vector<double> &event_times, double trend) const;
	// The source time of each recorded event's raw projection (the press: its own).
	std::vector<double> raw_times() const;

	static void bind(gdx::ClassBinder<DragProjectorClass> &b);
};

} // namespace dragimation
