#include "classdb.h"

#include <string>

namespace gdx {

namespace {

std::vector<std::string> &registered() {
	static std::vector<std::string> classes;
	return classes;
}

} // namespace

GDExtensionPropertyInfo property_info(GDExtensionVariantType type, const char *arg_name) {
	GDExtensionPropertyInfo info{};
	info.type = type;
	info.name = const_cast<void *>(name(arg_name));
	info.class_name = const_cast<void *>(name(""));
	info.hint = 0;
	info.hint_string = const_cast<void *>(empty_string());
	info.usage = 6; // PROPERTY_USAGE_DEFAULT
	return info;
}

namespace detail {

void register_class(
        const char *class_name, const char *parent, GDExtensionClassCreateInstance2 create, GDExtensionClassFreeInstance free_instance) {
	GDExtensionClassCreationInfo4 info{};
	info.is_virtual = 0;
	info.is_abstract = 0;
	info.is_exposed = 1;
	info.is_runtime = 0;
	info.icon_path = empty_string();
	info.create_instance_func = create;
	info.free_instance_func = free_instance;
	info.class_userdata = nullptr;
	api.classdb_register_extension_class4(api.library, name(class_name), name(parent), &info);
	registered().push_back(class_name);
}

GDExtensionObjectPtr construct(const char *class_name, const char *parent, Instance *instance) {
	GDExtensionObjectPtr object = api.classdb_construct_object2(name(parent));
	instance->owner = object;
	api.object_set_instance(object, name(class_name), instance);
	return object;
}

} // namespace detail

void unregister_classes() {
	auto &classes = registered();
	for (auto it = classes.rbegin(); it != classes.rend(); ++it) {
		api.classdb_unregister_extension_class(api.library, name(it->c_str()));
	}
	classes.clear();
}

} // namespace gdx
