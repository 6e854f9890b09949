// DragimationSmoke: proves every type the binding converts, both call paths.
// It lives in a test library of its own (smoke_entry.cpp), never the product.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "binding/classdb.h"

namespace dragimation {

struct SmokeClass : gdx::Instance {
	std::int64_t calls = 0;

	double add(double a, double b);
	std::int64_t twice(std::int64_t n);
	bool negate(bool b);
	std::string greet(const std::string &who);
	std::string name_text(const gdx::Name &n);
	std::vector<double> scaled(const std::vector<double> &values, double factor);
	std::vector<float> halves(const std::vector<float> &values);
	std::vector<std::int32_t> reversed(const std::vector<std::int32_t> &values);
	std::vector<gdx::Vector2> swapped(const std::vector<gdx::Vector2> &values);
	std::vector<gdx::Vector3> lifted(const std::vector<gdx::Vector3> &values, double dz);
	gdx::Dictionary describe(const gdx::Dictionary &input);
	bool is_a_class(const gdx::Object &object, const std::string &class_name);
	std::int64_t get_calls() const;

	static void bind(gdx::ClassBinder<SmokeClass> &b);
};

} // namespace dragimation
