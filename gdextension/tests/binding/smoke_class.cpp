#include "smoke_class.h"

#include <algorithm>

namespace dragimation {

double SmokeClass::add(double a, double b) {
	++calls;
	return a + b;
}

std::int64_t SmokeClass::twice(std::int64_t n) {
	++calls;
	return n * 2;
}

bool SmokeClass::negate(bool b) {
	++calls;
	return !b;
}

std::string SmokeClass::greet(const std::string &who) {
	++calls;
	return "Hello, " + who + "!";
}

std::string SmokeClass::name_text(const gdx::Name &n) {
	++calls;
	return n.text;
}

std::vector<double> SmokeClass::scaled(const std::vector<double> &values, double factor) {
	++calls;
	std::vector<double> out(values);
	for (double &v : out) {
		v *= factor;
	}
	return out;
}

std::vector<float> SmokeClass::halves(const std::vector<float> &values) {
	++calls;
	std::vector<float> out(values);
	for (float &v : out) {
		v *= 0.5f;
	}
	return out;
}

std::vector<std::int32_t> SmokeClass::reversed(const std::vector<std::int32_t> &values) {
	++calls;
	return std::vector<std::int32_t>(values.rbegin(), values.rend());
}

std::vector<gdx::Vector2> SmokeClass::swapped(const std::vector<gdx::Vector2> &values) {
	++calls;
	std::vector<gdx::Vector2> out(values);
	for (auto &v : out) {
		std::swap(v.x, v.y);
	}
	return out;
}

std::vector<gdx::Vector3> SmokeClass::lifted(const std::vector<gdx::Vector3> &values, double dz) {
	++calls;
	std::vector<gdx::Vector3> out(values);
	for (auto &v : out) {
		v.z += static_cast<float>(dz);
	}
	return out;
}

gdx::Dictionary SmokeClass::describe(const gdx::Dictionary &input) {
	++calls;
	gdx::Dictionary out;
	std::vector<double> values;
	const gdx::Variant *v = input.get("values");
	const bool found = v != nullptr && gdx::from_variant(*v, &values);
	out.set("found", gdx::to_variant(found));
	out.set("count", gdx::to_variant(static_cast<std::int64_t>(values.size())));
	double sum = 0.0;
	for (double x : values) {
		sum += x;
	}
	out.set("sum", gdx::to_variant(sum));
	out.set("label", gdx::to_variant(std::string("smoke")));
	return out;
}

bool SmokeClass::is_a_class(const gdx::Object &object, const std::string &class_name) {
	++calls;
	return gdx::is_a(object, class_name.c_str());
}

std::int64_t SmokeClass::get_calls() const {
	return calls;
}

void SmokeClass::bind(gdx::ClassBinder<SmokeClass> &b) {
	b.method<&SmokeClass::add>("add", {"a", "b"});
	b.method<&SmokeClass::twice>("twice", {"n"});
	b.method<&SmokeClass::negate>("negate", {"value"});
	b.method<&SmokeClass::greet>("greet", {"who"});
	b.method<&SmokeClass::name_text>("name_text", {"name"});
	b.method<&SmokeClass::scaled>("scaled", {"values", "factor"});
	b.method<&SmokeClass::halves>("halves", {"values"});
	b.method<&SmokeClass::reversed>("reversed", {"values"});
	b.method<&SmokeClass::swapped>("swapped", {"values"});
	b.method<&SmokeClass::lifted>("lifted", {"values", "dz"});
	b.method<&SmokeClass::describe>("describe", {"input"});
	b.method<&SmokeClass::is_a_class>("is_a_class", {"object", "class_name"});
	b.method<&SmokeClass::get_calls>("get_calls");
}

} // namespace dragimation
