#include "motion_path_class.h"

namespace dragimation {

namespace {

Vec3 vec3(const gdx::Vector3 &p) {
	return {p.x, p.y, p.z};
}
Vec3 vec3(const gdx::Vector2 &p) {
	return {p.x, p.y, 0.0};
}

template <class V> std::vector<Vec3> all_from_godot(const std::vector<V> &points) {
	std::vector<Vec3> out;
	out.reserve(points.size());
	for (const V &p : points) {
		out.push_back(vec3(p));
	}
	return out;
}

template <class V, V (*Convert)(Vec3)> std::vector<V> all_to_godot(const std::vector<Vec3> &points) {
	std::vector<V> out;
	out.reserve(points.size());
	for (const Vec3 &p : points) {
		out.push_back(Convert(p));
	}
	return out;
}

} // namespace

std::vector<Vec3> from_godot(const std::vector<gdx::Vector3> &points) {
	return all_from_godot(points);
}
std::vector<Vec3> from_godot(const std::vector<gdx::Vector2> &points) {
	return all_from_godot(points);
}

gdx::Vector3 to_godot3(Vec3 v) {
	return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}
gdx::Vector2 to_godot2(Vec3 v) {
	return {static_cast<float>(v.x), static_cast<float>(v.y)};
}
std::vector<gdx::Vector3> to_godot3(const std::vector<Vec3> &points) {
	return all_to_godot<gdx::Vector3, to_godot3>(points);
}
std::vector<gdx::Vector2> to_godot2(const std::vector<Vec3> &points) {
	return all_to_godot<gdx::Vector2, to_godot2>(points);
}

std::int64_t MotionPathClass::build_2d(
        const std::vector<double> &times, const std::vector<gdx::Vector2> &points, double spacing, double sigma) {
	return report(path.build(times, from_godot(points), spacing, sigma));
}

void MotionPathClass::bind(gdx::ClassBinder<MotionPathClass> &b) {
	b.method<&MotionPathClass::build_2d>("build_2d", {"times", "points", "spacing", "sigma"});
	b.message_getter<&MotionPathClass::get_error_message>("get_error_message");
	b.method<&MotionPathClass::get_length>("get_length");
	b.method<&MotionPathClass::get_sample_count>("get_sample_count");
	b.method<&MotionPathClass::get_start_time>("get_start_time");
	b.method<&MotionPathClass::get_end_time>("get_end_time");
	b.method<&MotionPathClass::get_times>("get_times");
	b.method<&MotionPathClass::get_arcs>("get_arcs");
	b.method<&MotionPathClass::get_points>("get_points");
	b.method<&MotionPathClass::get_points_2d>("get_points_2d");
	b.method<&MotionPathClass::get_projection_points>("get_projection_points");
	b.method<&MotionPathClass::point_at>("point_at", {"arc"});
	b.method<&MotionPathClass::time_at>("time_at", {"arc"});
	b.method<&MotionPathClass::arc_at_time>("arc_at_time", {"time"});
}

} // namespace dragimation
