#include "track_keys_class.h"

#include <cmath>
#include <string>

namespace dragimation {

namespace {

struct AnimationMethods {
	gdx::ClassTag animation{"Animation"};
	gdx::EngineMethod track_count{"Animation", "get_track_count", gdx::kHash_Animation_get_track_count};
	gdx::EngineMethod key_count{"Animation", "track_get_key_count", gdx::kHash_Animation_track_get_key_count};
	gdx::EngineMethod key_time{"Animation", "track_get_key_time", gdx::kHash_Animation_track_get_key_time};
	gdx::EngineMethod key_transition{"Animation", "track_get_key_transition", gdx::kHash_Animation_track_get_key_transition};
	gdx::EngineMethod key_value{"Animation", "track_get_key_value", gdx::kHash_Animation_track_get_key_value};
	gdx::EngineMethod insert_key{"Animation", "track_insert_key", gdx::kHash_Animation_track_insert_key};
	gdx::EngineMethod remove_key{"Animation", "track_remove_key", gdx::kHash_Animation_track_remove_key};

	bool available() const {
		return track_count.available() && key_count.available() && key_time.available() && key_transition.available() &&
		       key_value.available() && insert_key.available() && remove_key.available();
	}
};

const AnimationMethods &methods() {
	static const AnimationMethods m;
	return m;
}

std::int64_t call_int(const gdx::EngineMethod &method, const gdx::Object &a, std::int64_t track) {
	const GDExtensionConstTypePtr args[1] = {&track};
	std::int64_t out = 0;
	method.call(a, args, &out);
	return out;
}

double call_key_double(const gdx::EngineMethod &method, const gdx::Object &a, std::int64_t track, std::int64_t key) {
	const GDExtensionConstTypePtr args[2] = {&track, &key};
	double out = 0.0;
	method.call(a, args, &out);
	return out;
}

// Godot's is_equal_approx for doubles (CMP_EPSILON, relative above 1): the
// test by which Animation's insert takes a key for the one before it.
bool godot_equal_approx(double a, double b) {
	if (a == b) {
		return true;
	}
	const double epsilon = 0.00001;
	double tolerance = epsilon * std::fabs(a);
	if (tolerance < epsilon) {
		tolerance = epsilon;
	}
	return std::fabs(a - b) < tolerance;
}

} // namespace

std::int64_t TrackKeysClass::key_count(const gdx::Object &animation, std::int64_t track) {
	if (!methods().animation.holds(animation)) {
		report(Status::fail(Code::invalid_argument, "no Animation was given"));
		return -1;
	}
	if (!methods().available()) {
		report(Status::fail(Code::invalid_argument, "this Godot lacks an Animation method the retimer calls"));
		return -1;
	}
	const std::int64_t tracks = call_int(methods().track_count, animation, 0);
	if (track < 0 || track >= tracks) {
		report(Status::fail(Code::invalid_argument, "the animation has no track " + std::to_string(track)));
		return -1;
	}
	return call_int(methods().key_count, animation, track);
}

std::vector<double> TrackKeysClass::get_times(const gdx::Object &animation, std::int64_t track) {
	const std::int64_t count = key_count(animation, track);
	std::vector<double> out(static_cast<std::size_t>(count > 0 ? count : 0));
	for (std::int64_t k = 0; k < count; ++k) {
		out[static_cast<std::size_t>(k)] = call_key_double(methods().key_time, animation, track, k);
	}
	return out;
}

std::int64_t TrackKeysClass::first_close_key(const std::vector<double> &times) {
	for (std::size_t k = 1; k < times.size(); ++k) {
		if (godot_equal_approx(times[k - 1], times[k])) {
			return static_cast<std::int64_t>(k);
		}
	}
	return -1;
}

std::int64_t TrackKeysClass::first_moved_key(const gdx::Object &animation, std::int64_t track, const std::vector<double> &times) {
	const std::int64_t count = key_count(animation, track);
	if (count < 0) {
		return 0;
	}
	const std::int64_t given = static_cast<std::int64_t>(times.size());
	const std::int64_t common = count < given ? count : given;
	for (std::int64_t k = 0; k < common; ++k) {
		if (call_key_double(methods().key_time, animation, track, k) != times[static_cast<std::size_t>(k)]) {
			return k;
		}
	}
	return count == given ? -1 : common;
}

std::int64_t TrackKeysClass::rebuild(
        const gdx::Object &animation, std::int64_t track, const std::vector<double> &times, const gdx::Array &values) {
	const std::int64_t count = key_count(animation, track);
	if (count < 0) {
		return kErrInvalidParameter;
	}
	if (static_cast<std::int64_t>(times.size()) != count) {
		return report(Status::fail(Code::invalid_argument,
		        "the track has " + std::to_string(count) + " keys and " + std::to_string(times.size()) + " times were given"));
	}
	const std::int64_t given = values.size();
	if (given != 0 && given != count) {
		return report(Status::fail(Code::invalid_argument,
		        "the track has " + std::to_string(count) + " keys and " + std::to_string(given) + " values were given"));
	}
	const AnimationMethods &m = methods();
	std::vector<gdx::Variant> kept(static_cast<std::size_t>(given == 0 ? count : 0));
	std::vector<double> transitions(static_cast<std::size_t>(count));
	for (std::int64_t k = 0; k < count; ++k) {
		const GDExtensionConstTypePtr args[2] = {&track, &k};
		if (given == 0) {
			m.key_value.call(animation, args, kept[static_cast<std::size_t>(k)].ptr());
		}
		m.key_transition.call(animation, args, &transitions[static_cast<std::size_t>(k)]);
	}
	// From the last key, so no removal shifts the keys after it.
	for (std::int64_t k = count - 1; k >= 0; --k) {
		const GDExtensionConstTypePtr args[2] = {&track, &k};
		m.remove_key.call(animation, args, nullptr);
	}
	std::int64_t merged = -1;
	for (std::int64_t k = 0; k < count; ++k) {
		const std::size_t i = static_cast<std::size_t>(k);
		double time = times[i];
		const void *value = given == 0 ? kept[i].ptr() : values.at(k).ptr();
		const GDExtensionConstTypePtr args[4] = {&track, &time, value, &transitions[i]};
		std::int64_t at = -1;
		m.insert_key.call(animation, args, &at);
		if (at != k && merged < 0) {
			merged = k;
		}
	}
	if (merged >= 0) {
		return report(Status::fail(
		        Code::invalid_data, "key " + std::to_string(merged) + " was taken for the one before it: the times are not apart"));
	}
	return report(Status::success());
}

void TrackKeysClass::bind(gdx::ClassBinder<TrackKeysClass> &b) {
	b.message_getter<&TrackKeysClass::get_error_message>("get_error_message");
	b.method<&TrackKeysClass::get_times>("get_times", {"animation", "track"});
	b.method<&TrackKeysClass::first_close_key>("first_close_key", {"times"});
	b.method<&TrackKeysClass::first_moved_key>("first_moved_key", {"animation", "track", "times"});
	b.method<&TrackKeysClass::rebuild>("rebuild", {"animation", "track", "times", "values"});
}

} // namespace dragimation
