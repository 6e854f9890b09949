#include "builtins.h"

#include <cstddef>

namespace gdx {

namespace {

constexpr int kTypeCount = GDEXTENSION_VARIANT_TYPE_VARIANT_MAX;
BuiltinOps g_ops[kTypeCount];

// Hashes of the built-in methods from extension_api.json; they are part of the
// compatibility contract and do not change between Godot versions.
constexpr GDExtensionInt kSizeHash = 3173160232;
constexpr GDExtensionInt kResizeHash = 848867239;
constexpr GDExtensionInt kHasHash = 3680194679;

GDExtensionPtrBuiltInMethod builtin_method(GDExtensionVariantType type, const char *name, GDExtensionInt hash) {
	StringName method(name);
	return api.variant_get_ptr_builtin_method(type, method.ptr(), hash);
}

bool load_type(GDExtensionVariantType type, bool has_destructor) {
	BuiltinOps &o = g_ops[type];
	o.make = api.variant_get_ptr_constructor(type, 0);
	o.copy = api.variant_get_ptr_constructor(type, 1);
	o.destroy = has_destructor ? api.variant_get_ptr_destructor(type) : nullptr;
	return o.make != nullptr && o.copy != nullptr && (!has_destructor || o.destroy != nullptr);
}

} // namespace

const BuiltinOps &ops(GDExtensionVariantType type) {
	return g_ops[type];
}

bool load_builtins() {
	// StringName first: looking up methods below needs it.
	bool ok = load_type(GDEXTENSION_VARIANT_TYPE_STRING_NAME, true);
	ok = load_type(GDEXTENSION_VARIANT_TYPE_STRING, true) && ok;
	ok = load_type(GDEXTENSION_VARIANT_TYPE_DICTIONARY, true) && ok;
	ok = load_type(GDEXTENSION_VARIANT_TYPE_ARRAY, true) && ok;
	const GDExtensionVariantType packed[] = {
	        GDEXTENSION_VARIANT_TYPE_PACKED_FLOAT64_ARRAY,
	        GDEXTENSION_VARIANT_TYPE_PACKED_FLOAT32_ARRAY,
	        GDEXTENSION_VARIANT_TYPE_PACKED_INT32_ARRAY,
	        GDEXTENSION_VARIANT_TYPE_PACKED_VECTOR2_ARRAY,
	        GDEXTENSION_VARIANT_TYPE_PACKED_VECTOR3_ARRAY,
	};
	if (!ok) {
		return false;
	}
	for (GDExtensionVariantType type : packed) {
		ok = load_type(type, true) && ok;
		g_ops[type].size = builtin_method(type, "size", kSizeHash);
		g_ops[type].resize = builtin_method(type, "resize", kResizeHash);
		ok = ok && g_ops[type].size != nullptr && g_ops[type].resize != nullptr;
	}
	g_ops[GDEXTENSION_VARIANT_TYPE_DICTIONARY].has = builtin_method(GDEXTENSION_VARIANT_TYPE_DICTIONARY, "has", kHasHash);
	g_ops[GDEXTENSION_VARIANT_TYPE_ARRAY].size = builtin_method(GDEXTENSION_VARIANT_TYPE_ARRAY, "size", kSizeHash);
	return ok && g_ops[GDEXTENSION_VARIANT_TYPE_DICTIONARY].has != nullptr && g_ops[GDEXTENSION_VARIANT_TYPE_ARRAY].size != nullptr;
}

String::String(const std::string &text) : Builtin(Uninitialized{}) {
	api.string_new_with_utf8_chars_and_len2(storage_, text.data(), static_cast<GDExtensionInt>(text.size()));
}

void String::assign(const std::string &text) {
	destroy();
	api.string_new_with_utf8_chars_and_len2(storage_, text.data(), static_cast<GDExtensionInt>(text.size()));
}

std::string String::utf8() const {
	const GDExtensionInt n = api.string_to_utf8_chars(storage_, nullptr, 0);
	std::string out(static_cast<std::size_t>(n), '\0');
	if (n > 0) {
		api.string_to_utf8_chars(storage_, out.data(), n);
	}
	return out;
}

StringName::StringName(const char *text) : Builtin(Uninitialized{}) {
	api.string_name_new_with_utf8_chars(storage_, text);
}

std::string StringName::utf8() const {
	// String's constructor 2 takes a StringName.
	static GDExtensionPtrConstructor from_name = api.variant_get_ptr_constructor(GDEXTENSION_VARIANT_TYPE_STRING, 2);
	String text{Uninitialized{}};
	const GDExtensionConstTypePtr args[1] = {storage_};
	from_name(text.ptr(), args);
	return text.utf8();
}

Variant::Variant() {
	api.variant_new_nil(storage_);
}
Variant::Variant(const Variant &other) {
	api.variant_new_copy(storage_, other.storage_);
}
Variant &Variant::operator=(const Variant &other) {
	if (this != &other) {
		api.variant_destroy(storage_);
		api.variant_new_copy(storage_, other.storage_);
	}
	return *this;
}
Variant::~Variant() {
	api.variant_destroy(storage_);
}
GDExtensionVariantType Variant::type() const {
	return api.variant_get_type(storage_);
}

template <GDExtensionVariantType T, class E> std::int64_t Packed<T, E>::size() const {
	std::int64_t n = 0;
	ops(T).size(const_cast<void *>(this->ptr()), nullptr, &n, 0);
	return n;
}

template <GDExtensionVariantType T, class E> void Packed<T, E>::resize(std::int64_t n) {
	std::int64_t result = 0;
	const GDExtensionConstTypePtr args[1] = {&n};
	ops(T).resize(this->ptr(), args, &result, 1);
}

namespace {

template <GDExtensionVariantType T> struct Index;
template <> struct Index<GDEXTENSION_VARIANT_TYPE_PACKED_FLOAT64_ARRAY> {
	static void *at(void *p) { return api.packed_float64_array_operator_index(p, 0); }
	static const void *at(const void *p) { return api.packed_float64_array_operator_index_const(p, 0); }
};
template <> struct Index<GDEXTENSION_VARIANT_TYPE_PACKED_FLOAT32_ARRAY> {
	static void *at(void *p) { return api.packed_float32_array_operator_index(p, 0); }
	static const void *at(const void *p) { return api.packed_float32_array_operator_index_const(p, 0); }
};
template <> struct Index<GDEXTENSION_VARIANT_TYPE_PACKED_INT32_ARRAY> {
	static void *at(void *p) { return api.packed_int32_array_operator_index(p, 0); }
	static const void *at(const void *p) { return api.packed_int32_array_operator_index_const(p, 0); }
};
template <> struct Index<GDEXTENSION_VARIANT_TYPE_PACKED_VECTOR2_ARRAY> {
	static void *at(void *p) { return api.packed_vector2_array_operator_index(p, 0); }
	static const void *at(const void *p) { return api.packed_vector2_array_operator_index_const(p, 0); }
};
template <> struct Index<GDEXTENSION_VARIANT_TYPE_PACKED_VECTOR3_ARRAY> {
	static void *at(void *p) { return api.packed_vector3_array_operator_index(p, 0); }
	static const void *at(const void *p) { return api.packed_vector3_array_operator_index_const(p, 0); }
};

} // namespace

// Element 0 of a non-empty packed array is the start of its contiguous
// storage; indexing an empty one makes the engine print an error.
template <GDExtensionVariantType T, class E> E *Packed<T, E>::data() {
	return size() > 0 ? static_cast<E *>(Index<T>::at(this->ptr())) : nullptr;
}

template <GDExtensionVariantType T, class E> const E *Packed<T, E>::data() const {
	return size() > 0 ? static_cast<const E *>(Index<T>::at(this->ptr())) : nullptr;
}

template class Packed<GDEXTENSION_VARIANT_TYPE_PACKED_FLOAT64_ARRAY, double>;
template class Packed<GDEXTENSION_VARIANT_TYPE_PACKED_FLOAT32_ARRAY, float>;
template class Packed<GDEXTENSION_VARIANT_TYPE_PACKED_INT32_ARRAY, std::int32_t>;
template class Packed<GDEXTENSION_VARIANT_TYPE_PACKED_VECTOR2_ARRAY, Vector2>;
template class Packed<GDEXTENSION_VARIANT_TYPE_PACKED_VECTOR3_ARRAY, Vector3>;

std::int64_t Array::size() const {
	std::int64_t n = 0;
	ops(GDEXTENSION_VARIANT_TYPE_ARRAY).size(const_cast<std::uint8_t *>(storage_), nullptr, &n, 0);
	return n;
}

const Variant &Array::at(std::int64_t i) const {
	return *static_cast<const Variant *>(api.array_operator_index_const(storage_, i));
}

namespace {

Variant key_variant(const char *key) {
	static GDExtensionVariantFromTypeConstructorFunc from_string = api.get_variant_from_type_constructor(GDEXTENSION_VARIANT_TYPE_STRING);
	String text{std::string(key)};
	Variant v{Uninitialized{}};
	from_string(v.ptr(), text.ptr());
	return v;
}

} // namespace

bool Dictionary::has(const char *key) const {
	const Variant k = key_variant(key);
	GDExtensionBool result = 0;
	const GDExtensionConstTypePtr args[1] = {k.ptr()};
	ops(GDEXTENSION_VARIANT_TYPE_DICTIONARY).has(const_cast<std::uint8_t *>(storage_), args, &result, 1);
	return result != 0;
}

const Variant *Dictionary::get(const char *key) const {
	if (!has(key)) {
		return nullptr;
	}
	const Variant k = key_variant(key);
	return static_cast<const Variant *>(api.dictionary_operator_index_const(storage_, k.ptr()));
}

void Dictionary::set(const char *key, const Variant &value) {
	const Variant k = key_variant(key);
	auto *slot = static_cast<Variant *>(api.dictionary_operator_index(storage_, k.ptr()));
	*slot = value;
}

} // namespace gdx
