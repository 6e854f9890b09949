#include "drag_projector_class.h"

#include "../core/path_fit.h"
#include "../core/path_fit_trend.h"
#include "motion_path_class.h"

namespace dragimation {

namespace {

gdx::Dictionary describe(const Projection &p) {
	gdx::Dictionary d;
	d.set("moved", gdx::to_variant(p.moved));
	d.set("arc", gdx::to_variant(p.arc));
	d.set("time", gdx::to_variant(p.time));
	d.set("raw_time", gdx::to_variant(p.raw_time));
	d.set("point", gdx::to_variant(to_godot2(p.point)));
	return d;
}

} // namespace

std::int64_t DragProjectorClass::set_path_2d(
        const std::vector<double> &times, const std::vector<gdx::Vector2> &points, double spacing, double sigma) {
	projector.end();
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
	return report(projector.begin_at_time({press.x, press.y, 0.0}, radius, start_time));
}

gdx::Dictionary DragProjectorClass::move(gdx::Vector2 cursor) {
	return describe(projector.move({cursor.x, cursor.y, 0.0}));
}

gdx::Vector2 DragProjectorClass::get_active_point() const {
	return to_godot2(path.point_at(projector.active_arc()));
}

std::vector<gdx::Vector2> DragProjectorClass::get_points_2d() const {
	return to_godot2(path.points());
}

std::vector<double> DragProjectorClass::fit_times(const std::vector<gdx::Vector2> &cursors, const std::vector<double> &live_arcs,
        double band, const std::vector<double> &event_times, double trend) const {
	const std::vector<Vec3> points = from_godot(cursors);
	if (path.size() < 2) {
		return {};
	}
	const std::vector<double> arcs =
	        fit_arcs(path, points, live_arcs, band, rounded.size() == path.size() ? rounded.projection_points() : std::vector<Vec3>{});
	return trend_times(path, event_times, arcs, trend, jitter_variance(points));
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
	b.method<&DragProjectorClass::fit_times>("fit_times", {"cursors", "live_arcs", "band", "times", "trend"});
}

} // namespace dragimation
