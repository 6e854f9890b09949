// Owning wrappers over Godot's built-in types, as opaque storage the engine
// constructs and destroys through the interface. Sizes are those of the
// float_64 build configuration (64-bit, single-precision real_t).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "api.h"

namespace gdx {

struct BuiltinOps {
	GDExtensionPtrConstructor make = nullptr;     // default constructor
	GDExtensionPtrConstructor copy = nullptr;     // copy constructor
	GDExtensionPtrDestructor destroy = nullptr;   // null for types without one
	GDExtensionPtrBuiltInMethod size = nullptr;   // packed arrays only
	GDExtensionPtrBuiltInMethod resize = nullptr; // packed arrays only
	GDExtensionPtrBuiltInMethod has = nullptr;    // Dictionary only
};

// Loads the constructor, destructor and method pointers; false if any is missing.
bool load_builtins();
const BuiltinOps &ops(GDExtensionVariantType type);

// Marks storage the engine will initialise itself (a variant-to-type conversion).
struct Uninitialized {};

template <GDExtensionVariantType T, std::size_t N> class Builtin {
public:
	static constexpr GDExtensionVariantType variant_type = T;

	Builtin() { ops(T).make(storage_, nullptr); }
	explicit Builtin(Uninitialized) {}
	Builtin(const Builtin &other) {
		const GDExtensionConstTypePtr args[1] = {other.storage_};
		ops(T).copy(storage_, args);
	}
	Builtin &operator=(const Builtin &other) {
		if (this != &other) {
			destroy();
			const GDExtensionConstTypePtr args[1] = {other.storage_};
			ops(T).copy(storage_, args);
		}
		return *this;
	}
	~Builtin() { destroy(); }

	void *ptr() { return storage_; }
	const void *ptr() const { return storage_; }

protected:
	void destroy() {
		if (ops(T).destroy != nullptr) {
			ops(T).destroy(storage_);
		}
	}

	alignas(8) std::uint8_t storage_[N];
};

class String : public Builtin<GDEXTENSION_VARIANT_TYPE_STRING, 8> {
public:
	using Builtin::Builtin;
	explicit String(const std::string &text);
	std::string utf8() const;
	void assign(const std::string &text);
};

class StringName : public Builtin<GDEXTENSION_VARIANT_TYPE_STRING_NAME, 8> {
public:
	using Builtin::Builtin;
	explicit StringName(const char *text);
	std::string utf8() const;
};

class Variant {
public:
	Variant();
	explicit Variant(Uninitialized) {}
	Variant(const Variant &other);
	Variant &operator=(const Variant &other);
	~Variant();

	GDExtensionVariantType type() const;
	void *ptr() { return storage_; }
	const void *ptr() const { return storage_; }

private:
	alignas(8) std::uint8_t storage_[24];
};

template <GDExtensionVariantType T, class E> class Packed : public Builtin<T, 16> {
public:
	using Element = E;
	using Builtin<T, 16>::Builtin;

	std::int64_t size() const;
	void resize(std::int64_t n);
	// Valid while the array is not resized; null when empty.
	E *data();
	const E *data() const;
};

struct Vector2 {
	float x = 0.0f;
	float y = 0.0f;
};

struct Vector3 {
	float x = 0.0f;
	float y = 0.0f;
	float z = 0.0f;
};

using PackedFloat64Array = Packed<GDEXTENSION_VARIANT_TYPE_PACKED_FLOAT64_ARRAY, double>;
using PackedFloat32Array = Packed<GDEXTENSION_VARIANT_TYPE_PACKED_FLOAT32_ARRAY, float>;
using PackedInt32Array = Packed<GDEXTENSION_VARIANT_TYPE_PACKED_INT32_ARRAY, std::int32_t>;
using PackedVector2Array = Packed<GDEXTENSION_VARIANT_TYPE_PACKED_VECTOR2_ARRAY, Vector2>;
using PackedVector3Array = Packed<GDEXTENSION_VARIANT_TYPE_PACKED_VECTOR3_ARRAY, Vector3>;

template <class P> std::vector<typename P::Element> to_vector(const P &packed) {
	const std::int64_t n = packed.size();
	std::vector<typename P::Element> out(static_cast<std::size_t>(n));
	if (n > 0) {
		const auto *src = packed.data();
		for (std::int64_t i = 0; i < n; ++i) {
			out[static_cast<std::size_t>(i)] = src[i];
		}
	}
	return out;
}

template <class P> void assign(P *packed, const std::vector<typename P::Element> &values) {
	packed->resize(static_cast<std::int64_t>(values.size()));
	if (!values.empty()) {
		auto *dst = packed->data();
		for (std::size_t i = 0; i < values.size(); ++i) {
			dst[i] = values[i];
		}
	}
}

// A Variant array, read only: what JSON gives for a list.
class Array : public Builtin<GDEXTENSION_VARIANT_TYPE_ARRAY, 8> {
public:
	using Builtin::Builtin;
	std::int64_t size() const;
	// Element i, 0 <= i < size().
	const Variant &at(std::int64_t i) const;
};

class Dictionary : public Builtin<GDEXTENSION_VARIANT_TYPE_DICTIONARY, 8> {
public:
	using Builtin::Builtin;
	bool has(const char *key) const;
	// The value at key, or null when the key is missing.
	const Variant *get(const char *key) const;
	void set(const char *key, const Variant &value);
};

} // namespace gdx
