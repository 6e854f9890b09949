// Calls into the engine's own classes: an object handed to a bound method,
// the check of its class that makes calling its methods safe, and each
// method looked up once by class, name and hash (engine_methods.gen.h, made
// from the extension_api.json the same Godot dumps) and called by ptrcall.
#pragma once

#include <cstdint>

#include "api.h"
#include "engine_methods.gen.h"

namespace gdx {

// An engine object as a bound method's argument; null for a null Variant.
struct Object {
	GDExtensionObjectPtr ptr = nullptr;
};

// True when object is not null and is a class_name (or derives from one).
bool is_a(const Object &object, const char *class_name);

// The same check for one class, its tag looked up once (a check is then one
// engine call, not a name lookup as well).
class ClassTag {
public:
	explicit ClassTag(const char *class_name) : class_name_(class_name) {}
	bool holds(const Object &object) const;

private:
	const char *class_name_;
	mutable void *tag_ = nullptr;
};

// One method of an engine class. Its arguments cross as ptrcall takes them:
// an int as std::int64_t, a float as double, a Variant by its storage.
class EngineMethod {
public:
	EngineMethod(const char *class_name, const char *method, std::int64_t hash) : class_name_(class_name), method_(method), hash_(hash) {}

	// False when this Godot lacks the method (looked up on the first call).
	bool available() const;
	// Only when available() is true, on an object of its class.
	void call(const Object &object, const GDExtensionConstTypePtr *args, GDExtensionTypePtr result) const {
		api.object_method_bind_ptrcall(bind_, object.ptr, args, result);
	}

private:
	const char *class_name_;
	const char *method_;
	std::int64_t hash_;
	mutable GDExtensionMethodBindPtr bind_ = nullptr;
	mutable bool looked_up_ = false;
};

} // namespace gdx
