// DragimationMotionPath: a feature's motion path at regular arc-length spacing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "../core/motion_path.h"
#include "reporting.h"

namespace dragimation {

std::vector<Vec3> from_godot(const std::vector<gdx::Vector3> &points);
std::vector<Vec3> from_godot(const std::vector<gdx::Vector2> &points);
gdx::Vector3 to_godot3(Vec3 v);
gdx::Vector2 to_godot2(Vec3 v);
std::vector<gdx::Vector3> to_godot3(const std::vector<Vec3> &points);
std::vector<gdx::Vector2> to_godot2(const std::vector<Vec3> &points);

struct MotionPathClass : Reporting {
	MotionPath path;

	std::int64_t build_2d(const std::vector<double> &times, const std::vector<gdx::Vector2> &points, double spacing, double sigma);
	double get_length() const { return path.length(); }
	std::int64_t get_sample_count() const { return static_cast<std::int64_t>(path.size()); }
	double get_start_time() const { return path.start_time(); }
	double get_end_time() const { return path.end_time(); }
	std::vector<double> get_times() const { return path.times(); }
	std::vector<double> get_arcs() const { return path.arcs(); }
	std::vector<gdx::Vector3> get_points() const { return to_godot3(path.points()); }
	std::vector<gdx::Vector2> get_points_2d() const { return to_godot2(path.points()); }
	std::vector<gdx::Vector3> get_projection_points() const { return to_godot3(path.projection_points()); }
	gdx::Vector3 point_at(double s) const { return to_godot3(path.point_at(s)); }
	double time_at(double s) const { return path.time_at(s); }
	double arc_at_time(double t) const { return path.arc_at_time(t); }

	static void bind(gdx::ClassBinder<MotionPathClass> &b);
};

} // namespace dragimation
