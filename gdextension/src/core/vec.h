// A small 3-vector; 2D paths use z = 0 so one path type serves both.
#pragma once

#include <cmath>

namespace dragimation {

struct Vec3 {
	double x = 0.0;
	double y = 0.0;
	double z = 0.0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) {
	return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(Vec3 a, Vec3 b) {
	return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator*(Vec3 a, double s) {
	return {a.x * s, a.y * s, a.z * s};
}
inline double dot(Vec3 a, Vec3 b) {
	return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline double length(Vec3 a) {
	return std::sqrt(dot(a, a));
}
inline Vec3 lerp(Vec3 a, Vec3 b, double u) {
	return a + (b - a) * u;
}
inline bool is_finite(Vec3 a) {
	return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

} // namespace dragimation
