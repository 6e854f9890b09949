#include "time_map_reader.h"

#include <cstdint>
#include <string>
#include <vector>

#include "../binding/convert.h"

namespace dragimation {

namespace {

constexpr const char *kFormat = "dragimation-time-map";

// A JSON number: Godot's JSON gives floats, a Dictionary built in code may
// hold ints. Bools, strings and the rest are not numbers here.
bool read_number(const gdx::Variant &v, double *out) {
	if (v.type() == GDEXTENSION_VARIANT_TYPE_FLOAT) {
		return gdx::from_variant(v, out);
	}
	if (v.type() == GDEXTENSION_VARIANT_TYPE_INT) {
		std::int64_t i = 0;
		if (!gdx::from_variant(v, &i)) {
			return false;
		}
		*out = static_cast<double>(i);
		return true;
	}
	return false;
}

Status read_list(const gdx::Dictionary &d, const char *key, std::vector<double> *out) {
	const std::string name = std::string("\"") + key + "\"";
	const gdx::Variant *v = d.get(key);
	if (v == nullptr) {
		return Status::fail(Code::invalid_data, "time map " + name + " is missing");
	}
	switch (v->type()) {
		case GDEXTENSION_VARIANT_TYPE_ARRAY: {
			gdx::Array list;
			if (!gdx::from_variant(*v, &list)) {
				return Status::fail(Code::invalid_data, "time map " + name + " is not a list of numbers");
			}
			const std::int64_t n = list.size();
			out->resize(static_cast<std::size_t>(n));
			for (std::int64_t i = 0; i < n; ++i) {
				if (!read_number(list.at(i), &(*out)[static_cast<std::size_t>(i)])) {
					return Status::fail(Code::invalid_data, "time map " + name + " entry " + std::to_string(i) + " is not a number");
				}
			}
			break;
		}
		case GDEXTENSION_VARIANT_TYPE_PACKED_FLOAT64_ARRAY:
		case GDEXTENSION_VARIANT_TYPE_PACKED_FLOAT32_ARRAY:
			if (!gdx::from_variant(*v, out)) {
				return Status::fail(Code::invalid_data, "time map " + name + " is not a list of numbers");
			}
			break;
		default:
			return Status::fail(Code::invalid_data, "time map " + name + " is not a list of numbers");
	}
	return Status::success();
}

} // namespace

Status read_time_map(const gdx::Dictionary &d, TimeMap *out) {
	const gdx::Variant *v = d.get("format");
	std::string format;
	if (v == nullptr || v->type() != GDEXTENSION_VARIANT_TYPE_STRING || !gdx::from_variant(*v, &format) || format != kFormat) {
		return Status::fail(Code::invalid_data, "not a Dragimation time map (\"format\" must be \"dragimation-time-map\")");
	}
	v = d.get("version");
	double version = 0.0;
	if (v == nullptr || !read_number(*v, &version) || version != 1.0) {
		return Status::fail(Code::invalid_data, "unsupported time map version (\"version\" must be the number 1)");
	}
	std::vector<double> source;
	std::vector<double> playback;
	Status s = read_list(d, "source", &source);
	if (!s.ok()) {
		return s;
	}
	s = read_list(d, "playback", &playback);
	if (!s.ok()) {
		return s;
	}
	return out->assign_saved(source, playback);
}

} // namespace dragimation
