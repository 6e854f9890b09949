#include "drag_projector_class.h"

#include "../core/path_fit.h"
#include "../core/path_fit_trend.h"
#include "motion_path_class.h"

namespace dragimation {

std::int64_t DragProjectorClass::set_path_2d(
        const std::vector<double> &times, const std::vector<gdx::Vector2> &points, double spacing, double sigma) {
	projector.end();
	cursors.clear();
	live_arcs.clear();
	rounded = MotionPath();
	const std::int64_t built = report(path.build(times, from_godot(points), spacing, sigma));
	if (built == kOk && fit_rounding > 0.0) {
		return report(path.smoothed_copy(fit_rounding, &rounded));
	}
	return built;
}

std::int64_t DragProjectorClass::set_fit_rounding(double pixels) {
	const Status s = check_fit_rounding(pixels);
	if (s.ok()) {
		fit_rounding = pixels;
	}
	return report(s);
}

std::int64_t DragProjectorClass::begin(gdx::Vector2 press, double radius, double start_time) {
	const Vec3 at{press.x, press.y, 0.0};
	const std::int64_t started = report(projector.begin_at_time(at, radius, start_time));
	cursors.clear();
	live_arcs.clear();
	if (started == kOk) {
		cursors.push_back(at);
		live_arcs.push_back(projector.active_arc());
	}
	return started;
}

double DragProjectorClass::move(gdx::Vector2 cursor) {
	const Vec3 at{cursor.x, cursor.y, 0.0};
	const bool recorded = projector.active();
	const Projection moved = projector.advance(at);
	if (recorded) {
		cursors.push_back(at);
		live_arcs.push_back(moved.arc);
	}
	return moved.time;
}

gdx::Vector2 DragProjectorClass::get_active_point() const {
	return to_godot2(path.point_at(projector.active_arc()));
}

std::vector<gdx::Vector2> DragProjectorClass::get_points_2d() const {
	return to_godot2(path.points());
}

std::vector<double> DragProjectorClass::fit_times(double band, const std::vector<double> &event_times, double trend) const {
	if (path.size() < 2) {
		return {};
	}
	const std::vector<double> arcs =
	        fit_arcs(path, cursors, live_arcs, band, rounded.size() == path.size() ? rounded.projection_points() : std::vector<Vec3>{});
	return trend_times(path, event_times, arcs, trend, jitter_variance(cursors));
}

std::vector<double> DragProjectorClass::raw_times() const {
	std::vector<double> out;
	if (path.size() < 2) {
		return out;
	}
	out.reserve(live_arcs.size());
	for (std::size_t i = 0; i < live_arcs.size(); ++i) {
		out.push_back(path.time_at(i == 0 ? live_arcs[i] : projector.raw_arc(cursors[i], live_arcs[i])));
	}
	return out;
}

void DragProjectorClass::bind(gdx::ClassBinder<DragProjectorClass> &b) {
	b.method<&DragProjectorClass::set_path_2d>("set_path_2d", {"times", "points", "spacing", "sigma"});
	b.message_getter<&DragProjectorClass::get_error_message>("get_error_message");
	b.method<&DragProjectorClass::set_k>("set_k", {"k"});
	b.method<&DragProjectorClass::get_k>("get_k");
	b.method<&DragProjectorClass::begin>("begin", {"press", "radius", "start_time"});
	b.method<&DragProjectorClass::is_active>("is_active");
	b.method<&DragProjectorClass::end>("end");
	b.method<&DragProjectorClass::move>("move", {"cursor"});
	b.method<&DragProjectorClass::get_active_arc>("get_active_arc");
	b.method<&DragProjectorClass::get_active_time>("get_active_time");
	b.method<&DragProjectorClass::get_active_point>("get_active_point");
	b.method<&DragProjectorClass::get_sample_count>("get_sample_count");
	b.method<&DragProjectorClass::get_points_2d>("get_points_2d");
	b.method<&DragProjectorClass::set_hysteresis>("set_hysteresis", {"pixels"});
	b.method<&DragProjectorClass::get_hysteresis>("get_hysteresis");
	b.method<&DragProjectorClass::set_direction_weight>("set_direction_weight", {"pixels"});
	b.method<&DragProjectorClass::get_direction_weight>("get_direction_weight");
	b.method<&DragProjectorClass::set_fit_rounding>("set_fit_rounding", {"pixels"});
	b.method<&DragProjectorClass::get_fit_rounding>("get_fit_rounding");
	b.method<&DragProjectorClass::fit_times>("fit_times", {"band", "times", "trend"});
	b.method<&DragProjectorClass::raw_times>("raw_times");
}

} // namespace dragimation
