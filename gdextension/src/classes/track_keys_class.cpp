#include "track_keys_class.h"

#include <cmath>
#include <string>

namespace dragimation {

namespace {

struct AnimationMethods {
	gdx::ClassTag animation{"Animation"};
	gdx::EngineMethod get{"Object", "get", gdx::kHash_Object_get};
	gdx::EngineMethod track_count{"Animation", "get_track_count", gdx::kHash_Animation_get_track_count};
	gdx::EngineMethod track_type{"Animation", "track_get_type", gdx::kHash_Animation_track_get_type};
	gdx::EngineMethod set_transition{"Animation", "track_set_key_transition", gdx::kHash_Animation_track_set_key_transition};
	gdx::EngineMethod insert_position{"Animation", "position_track_insert_key", gdx::kHash_Animation_position_track_insert_key};
	gdx::EngineMethod insert_rotation{"Animation", "rotation_track_insert_key", gdx::kHash_Animation_rotation_track_insert_key};
	gdx::EngineMethod insert_scale{"Animation", "scale_track_insert_key", gdx::kHash_Animation_scale_track_insert_key};
	gdx::EngineMethod insert_blend_shape{"Animation", "blend_shape_track_insert_key", gdx::kHash_Animation_blend_shape_track_insert_key};
	gdx::EngineMethod key_count{"Animation", "track_get_key_count", gdx::kHash_Animation_track_get_key_count};
	gdx::EngineMethod key_time{"Animation", "track_get_key_time", gdx::kHash_Animation_track_get_key_time};
	gdx::EngineMethod key_transition{"Animation", "track_get_key_transition", gdx::kHash_Animation_track_get_key_transition};
	gdx::EngineMethod key_value{"Animation", "track_get_key_value", gdx::kHash_Animation_track_get_key_value};
	gdx::EngineMethod insert_key{"Animation", "track_insert_key", gdx::kHash_Animation_track_insert_key};
	gdx::EngineMethod remove_key{"Animation", "track_remove_key", gdx::kHash_Animation_track_remove_key};

	bool available() const {
		return get.available() && track_count.available() && track_type.available() && set_transition.available() &&
		       insert_position.available() && insert_rotation.available() && insert_scale.available() && insert_blend_shape.available() &&
		       key_count.available() && key_time.available() && key_transition.available() && key_value.available() &&
		       insert_key.available() && remove_key.available();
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

// Animation.TrackType values the rebuild reads whole.
enum TrackType : std::int64_t { kValue = 0, kPosition = 1, kRotation = 2, kScale = 3, kBlendShape = 4 };

// How many floats a 3D track kind's "tracks/N/keys" gives per key (time,
// transition, then the value's components), or 0 for the other kinds.
std::size_t floats_per_key(std::int64_t type) {
	switch (type) {
		case kPosition:
		case kScale:
			return 5;
		case kRotation:
			return 6;
		case kBlendShape:
			return 3;
		default:
			return 0;
	}
}

// The track's "tracks/N/keys" property: every key's value and transition in
// one call, exact (values and transitions are stored as these floats and
// Variants; only its times are rounded to 32 bits, and they are not used).
gdx::Variant whole_keys(const gdx::Object &a, std::int64_t track) {
	const std::string name = "tracks/" + std::to_string(track) + "/keys";
	const gdx::StringName property(name.c_str());
	const GDExtensionConstTypePtr args[1] = {property.ptr()};
	gdx::Variant out;
	methods().get.call(a, args, out.ptr());
	return out;
}

struct Quaternion {
	float x = 0.0f;
	float y = 0.0f;
	float z = 0.0f;
	float w = 1.0f;
};

// Inserts key k of a 3D track (its floats at f) through the track kind's
// own insert, as track_insert_key does, and sets its transition when it is
// not the default. Returns the index the key went to.
std::int64_t insert_3d(const gdx::Object &a, std::int64_t track, std::int64_t type, double time, const float *f) {
	const AnimationMethods &m = methods();
	std::int64_t at = -1;
	if (type == kRotation) {
		const Quaternion q{f[2], f[3], f[4], f[5]};
		const GDExtensionConstTypePtr args[3] = {&track, &time, &q};
		m.insert_rotation.call(a, args, &at);
	} else if (type == kBlendShape) {
		const double amount = f[2];
		const GDExtensionConstTypePtr args[3] = {&track, &time, &amount};
		m.insert_blend_shape.call(a, args, &at);
	} else {
		const gdx::Vector3 v{f[2], f[3], f[4]};
		const GDExtensionConstTypePtr args[3] = {&track, &time, &v};
		(type == kPosition ? m.insert_position : m.insert_scale).call(a, args, &at);
	}
	if (f[1] != 1.0f && at >= 0) {
		const double transition = f[1];
		const GDExtensionConstTypePtr args[3] = {&track, &at, &transition};
		m.set_transition.call(a, args, nullptr);
	}
	return at;
}

void remove_every_key(const gdx::Object &a, std::int64_t track, std::int64_t count) {
	// From the last key, so no removal shifts the keys after it.
	for (std::int64_t k = count - 1; k >= 0; --k) {
		const GDExtensionConstTypePtr args[2] = {&track, &k};
		methods().remove_key.call(a, args, nullptr);
	}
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
	// Godot would take such a key for the one before it while inserting,
	// after every key was removed: refuse before anything is written.
	const std::int64_t close = first_close_key(times);
	if (close > 0) {
		return report(Status::fail(Code::invalid_argument,
		        "keys " + std::to_string(close - 1) + " and " + std::to_string(close) + " would be too close for Godot to keep apart"));
	}
	const AnimationMethods &m = methods();
	const std::int64_t type = call_int(m.track_type, animation, track);
	const std::size_t stride = floats_per_key(type);
	std::int64_t merged = -1;
	if (given == 0 && stride > 0) {
		std::vector<float> floats;
		if (!gdx::from_variant(whole_keys(animation, track), &floats) || floats.size() != static_cast<std::size_t>(count) * stride) {
			return report(Status::fail(Code::invalid_data, "the track's keys cannot be read whole"));
		}
		remove_every_key(animation, track, count);
		for (std::int64_t k = 0; k < count; ++k) {
			const std::size_t i = static_cast<std::size_t>(k);
			if (insert_3d(animation, track, type, times[i], &floats[i * stride]) != k && merged < 0) {
				merged = k;
			}
		}
	} else {
		// Values and transitions: a value track gives them whole, any other
		// track key by key (or the caller gives the values).
		gdx::Array whole_values;
		std::vector<float> whole_transitions;
		std::vector<gdx::Variant> kept;
		std::vector<double> transitions(static_cast<std::size_t>(count));
		bool whole = false;
		if (given == 0 && type == kValue) {
			gdx::Dictionary keys;
			whole = gdx::from_variant(whole_keys(animation, track), &keys) && keys.get("values") != nullptr &&
			        keys.get("transitions") != nullptr && gdx::from_variant(*keys.get("values"), &whole_values) &&
			        gdx::from_variant(*keys.get("transitions"), &whole_transitions) && whole_values.size() == count &&
			        static_cast<std::int64_t>(whole_transitions.size()) == count;
			if (!whole) {
				return report(Status::fail(Code::invalid_data, "the track's keys cannot be read whole"));
			}
		}
		if (!whole) {
			kept.resize(static_cast<std::size_t>(given == 0 ? count : 0));
			for (std::int64_t k = 0; k < count; ++k) {
				const GDExtensionConstTypePtr args[2] = {&track, &k};
				if (given == 0) {
					m.key_value.call(animation, args, kept[static_cast<std::size_t>(k)].ptr());
				}
				m.key_transition.call(animation, args, &transitions[static_cast<std::size_t>(k)]);
			}
		}
		remove_every_key(animation, track, count);
		for (std::int64_t k = 0; k < count; ++k) {
			const std::size_t i = static_cast<std::size_t>(k);
			double time = times[i];
			double transition = whole ? static_cast<double>(whole_transitions[i]) : transitions[i];
			const void *value = whole ? whole_values.at(k).ptr() : given == 0 ? kept[i].ptr() : values.at(k).ptr();
			const GDExtensionConstTypePtr args[4] = {&track, &time, value, &transition};
			std::int64_t at = -1;
			m.insert_key.call(animation, args, &at);
			if (at != k && merged < 0) {
				merged = k;
			}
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
