#include "drag_projector_class.h"

#include <cmath>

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
		// The same samples as path (same input and spacing), smoothed.
		return report(rounded.build(times, from_godot(points), spacing, fit_rounding));
	}
	return built;
}

std::int64_t DragProjectorClass::set_fit_rounding(double pixels) {
	if (!(pixels >= 0.0 && pixels <= DragProjector::kMaxLength)) {
		return fail(kErrInvalidParameter, "the fit rounding must be a length from 0 to 1e6");
	}
	fit_rounding = pixels;
	return kOk;
}

std::int64_t DragProjectorClass::begin(gdx::Vector2 press, double radius, double start_time) {
	projector.end();
	if (path.size() < 2) {
		return fail(kErrUnconfigured, "no motion path to drag along");
	}
	if (!std::isfinite(press.x) || !std::isfinite(press.y)) {
		return fail(kErrInvalidParameter, "the press is not a finite point");
	}
	if (!(radius >= 0.0) || !std::isfinite(radius)) {
		return fail(kErrInvalidParameter, "the proximity radius must be a finite number, 0 or more");
	}
	if (!std::isfinite(start_time)) {
		return fail(kErrInvalidParameter, "the start time is not a finite number");
	}
	if (!projector.begin({press.x, press.y, 0.0}, radius, path.arc_at_time(start_time))) {
		return fail(kFailed, "the press was not near the feature");
	}
	return kOk;
}

gdx::Dictionary DragProjectorClass::move(gdx::Vector2 cursor) {
	return describe(projector.move({cursor.x, cursor.y, 0.0}));
}

gdx::Vector2 DragProjectorClass::get_active_point() const {
	return to_godot2(path.point_at(projector.active_arc()));
}

std::vector<gdx::Vector2> DragProjectorClass::get_points_2d() const {
	std::vector<gdx::Vector2> out;
	out.reserve(path.size());
	for (const Vec3 &p : path.points()) {
		out.push_back(to_godot2(p));
	}
	return out;
}

std::vector<double> DragProjectorClass::fit_times(const std::vector<gdx::Vector2> &cursors, const std::vector<double> &live_arcs,
        double band, const std::vector<double> &event_times, double trend) const {
	std::vector<Vec3> points;
	points.reserve(cursors.size());
	for (const auto &c : cursors) {
		points.push_back({c.x, c.y, 0.0});
	}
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
