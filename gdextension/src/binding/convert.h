// How each C++ value type of a bound method crosses the boundary: as a
// ptrcall argument or return slot, and as a Variant.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "builtins.h"
#include "engine.h"

namespace gdx {

// Native: the engine's representation in a ptrcall. from_native reads one;
// to_native writes into an already constructed one (a ptrcall return slot).
template <class T> struct Arg;

template <class T, class N, GDExtensionVariantType V, GDExtensionClassMethodArgumentMetadata M = GDEXTENSION_METHOD_ARGUMENT_METADATA_NONE>
struct PodArg {
	using Native = N;
	static constexpr GDExtensionVariantType type = V;
	static constexpr GDExtensionClassMethodArgumentMetadata metadata = M;
	static T from_native(const N &n) { return static_cast<T>(n); }
	static void to_native(N *n, const T &v) { *n = static_cast<N>(v); }
};

template <> struct Arg<bool> : PodArg<bool, GDExtensionBool, GDEXTENSION_VARIANT_TYPE_BOOL> {
	static bool from_native(const GDExtensionBool &n) { return n != 0; }
	static void to_native(GDExtensionBool *n, const bool &v) { *n = v ? 1 : 0; }
};
template <>
struct Arg<std::int64_t>
    : PodArg<std::int64_t, std::int64_t, GDEXTENSION_VARIANT_TYPE_INT, GDEXTENSION_METHOD_ARGUMENT_METADATA_INT_IS_INT64> {};
template <>
struct Arg<double> : PodArg<double, double, GDEXTENSION_VARIANT_TYPE_FLOAT, GDEXTENSION_METHOD_ARGUMENT_METADATA_REAL_IS_DOUBLE> {};
template <> struct Arg<Vector2> : PodArg<Vector2, Vector2, GDEXTENSION_VARIANT_TYPE_VECTOR2> {};
template <> struct Arg<Vector3> : PodArg<Vector3, Vector3, GDEXTENSION_VARIANT_TYPE_VECTOR3> {};

template <> struct Arg<std::string> {
	using Native = String;
	static constexpr GDExtensionVariantType type = GDEXTENSION_VARIANT_TYPE_STRING;
	static constexpr GDExtensionClassMethodArgumentMetadata metadata = GDEXTENSION_METHOD_ARGUMENT_METADATA_NONE;
	static std::string from_native(const String &n) { return n.utf8(); }
	static void to_native(String *n, const std::string &v) { n->assign(v); }
};

// A StringName argument, read as UTF-8 text.
struct Name {
	std::string text;
};
template <> struct Arg<Name> {
	using Native = StringName;
	static constexpr GDExtensionVariantType type = GDEXTENSION_VARIANT_TYPE_STRING_NAME;
	static constexpr GDExtensionClassMethodArgumentMetadata metadata = GDEXTENSION_METHOD_ARGUMENT_METADATA_NONE;
	static Name from_native(const StringName &n) { return {n.utf8()}; }
	static void to_native(StringName *n, const Name &v) { *n = StringName(v.text.c_str()); }
};

template <class P> struct PackedArg {
	using Native = P;
	static constexpr GDExtensionVariantType type = P::variant_type;
	static constexpr GDExtensionClassMethodArgumentMetadata metadata = GDEXTENSION_METHOD_ARGUMENT_METADATA_NONE;
	static std::vector<typename P::Element> from_native(const P &n) { return to_vector(n); }
	static void to_native(P *n, const std::vector<typename P::Element> &v) { assign(n, v); }
};
template <> struct Arg<std::vector<double>> : PackedArg<PackedFloat64Array> {};
template <> struct Arg<std::vector<float>> : PackedArg<PackedFloat32Array> {};
template <> struct Arg<std::vector<std::int32_t>> : PackedArg<PackedInt32Array> {};
template <> struct Arg<std::vector<Vector2>> : PackedArg<PackedVector2Array> {};
template <> struct Arg<std::vector<Vector3>> : PackedArg<PackedVector3Array> {};

// An engine object, by its pointer (ptrcall passes a pointer to it); the
// method checks its class (is_a) before calling anything on it.
template <> struct Arg<Object> {
	using Native = GDExtensionObjectPtr;
	static constexpr GDExtensionVariantType type = GDEXTENSION_VARIANT_TYPE_OBJECT;
	static constexpr GDExtensionClassMethodArgumentMetadata metadata = GDEXTENSION_METHOD_ARGUMENT_METADATA_NONE;
	static Object from_native(const GDExtensionObjectPtr &n) { return Object{n}; }
	static void to_native(GDExtensionObjectPtr *n, const Object &v) { *n = v.ptr; }
};

// Copied in and out like a plain value (their copies share the engine's data).
template <> struct Arg<Dictionary> : PodArg<Dictionary, Dictionary, GDEXTENSION_VARIANT_TYPE_DICTIONARY> {};
template <> struct Arg<Array> : PodArg<Array, Array, GDEXTENSION_VARIANT_TYPE_ARRAY> {};

// Natives that own memory need Uninitialized construction before the engine
// writes into them; plain values do not.
template <class N> struct Slot {
	N value{};
	void *ptr() { return &value; }
};
template <class N> struct OwnedSlot {
	N value{Uninitialized{}};
	void *ptr() { return value.ptr(); }
};
template <> struct Slot<String> : OwnedSlot<String> {};
template <> struct Slot<StringName> : OwnedSlot<StringName> {};
template <> struct Slot<Dictionary> : OwnedSlot<Dictionary> {};
template <> struct Slot<Array> : OwnedSlot<Array> {};
template <> struct Slot<PackedFloat64Array> : OwnedSlot<PackedFloat64Array> {};
template <> struct Slot<PackedFloat32Array> : OwnedSlot<PackedFloat32Array> {};
template <> struct Slot<PackedInt32Array> : OwnedSlot<PackedInt32Array> {};
template <> struct Slot<PackedVector2Array> : OwnedSlot<PackedVector2Array> {};
template <> struct Slot<PackedVector3Array> : OwnedSlot<PackedVector3Array> {};

template <class N> const void *native_ptr(const N &n) {
	return &n;
}
inline const void *native_ptr(const String &n) {
	return n.ptr();
}
inline const void *native_ptr(const StringName &n) {
	return n.ptr();
}
inline const void *native_ptr(const Dictionary &n) {
	return n.ptr();
}
inline const void *native_ptr(const Array &n) {
	return n.ptr();
}
template <GDExtensionVariantType T, class E> const void *native_ptr(const Packed<T, E> &n) {
	return n.ptr();
}

// Reads a Variant as T, converting like GDScript's strict rules (an int for
// a float, say). False when the Variant cannot become a T.
template <class T> bool from_variant(const Variant &v, T *out) {
	using A = Arg<T>;
	const GDExtensionVariantType have = v.type();
	const Variant *source = &v;
	Variant converted;
	if (have != A::type) {
		if (!api.variant_can_convert_strict(have, A::type)) {
			return false;
		}
		GDExtensionCallError error{};
		const GDExtensionConstVariantPtr args[1] = {v.ptr()};
		// variant_construct writes into uninitialised storage (and always
		// leaves a valid Variant there, Nil on failure).
		api.variant_destroy(converted.ptr());
		api.variant_construct(A::type, converted.ptr(), args, 1, &error);
		if (error.error != GDEXTENSION_CALL_OK) {
			return false;
		}
		source = &converted;
	}
	static GDExtensionTypeFromVariantConstructorFunc to_type = api.get_variant_to_type_constructor(A::type);
	Slot<typename A::Native> slot;
	to_type(slot.ptr(), const_cast<void *>(source->ptr()));
	*out = A::from_native(slot.value);
	return true;
}

template <class T> Variant to_variant(const T &value) {
	using A = Arg<T>;
	typename A::Native native{};
	A::to_native(&native, value);
	static GDExtensionVariantFromTypeConstructorFunc from_type = api.get_variant_from_type_constructor(A::type);
	Variant v{Uninitialized{}};
	from_type(v.ptr(), const_cast<void *>(native_ptr(native)));
	return v;
}

} // namespace gdx
