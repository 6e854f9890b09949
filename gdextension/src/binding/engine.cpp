#include "engine.h"

#include "names.h"

namespace gdx {

bool is_a(const Object &object, const char *class_name) {
	if (object.ptr == nullptr) {
		return false;
	}
	void *tag = api.classdb_get_class_tag(name(class_name));
	return tag != nullptr && api.object_cast_to(object.ptr, tag) != nullptr;
}

bool ClassTag::holds(const Object &object) const {
	if (tag_ == nullptr) {
		tag_ = api.classdb_get_class_tag(name(class_name_));
	}
	return object.ptr != nullptr && tag_ != nullptr && api.object_cast_to(object.ptr, tag_) != nullptr;
}

bool EngineMethod::available() const {
	if (!looked_up_) {
		bind_ = api.classdb_get_method_bind(name(class_name_), name(method_), hash_);
		looked_up_ = true;
	}
	return bind_ != nullptr;
}

} // namespace gdx
