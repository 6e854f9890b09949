// The library's entry point: load the interface, then register the classes
// at the scene level and unregister them on the way out.
#include "api.h"
#include "builtins.h"
#include "classdb.h"
#include "names.h"

#include "../classes/register_classes.h"
#include "doc_classes.gen.h"

namespace {

bool g_registered = false;

void initialize(void *, GDExtensionInitializationLevel level) {
	if (level == GDEXTENSION_INITIALIZATION_EDITOR) {
		// The class reference, so F1 in the editor explains each class.
		if (gdx::api.editor_help_load_xml != nullptr) {
			for (const auto &doc : dragimation::kDocClasses) {
				gdx::api.editor_help_load_xml(doc.xml, static_cast<GDExtensionInt>(doc.size));
			}
		}
		return;
	}
	if (level != GDEXTENSION_INITIALIZATION_SCENE) {
		return;
	}
	dragimation::register_classes();
	g_registered = true;
}

void deinitialize(void *, GDExtensionInitializationLevel level) {
	if (level != GDEXTENSION_INITIALIZATION_SCENE || !g_registered) {
		return;
	}
	gdx::unregister_classes();
	gdx::free_names();
	g_registered = false;
}

} // namespace

extern "C" {

#if defined(_WIN32)
__declspec(dllexport)
#else
__attribute__((visibility("default")))
#endif
        GDExtensionBool dragimation_library_init(GDExtensionInterfaceGetProcAddress get_proc_address, GDExtensionClassLibraryPtr library,
                GDExtensionInitialization *r_initialization) {
	if (!gdx::load_api(get_proc_address, library)) {
		return 0;
	}
	if (!gdx::load_builtins()) {
		gdx::print_error("Dragimation: a built-in type operation is missing from this Godot", __func__, __FILE__, __LINE__);
		return 0;
	}
	r_initialization->minimum_initialization_level = GDEXTENSION_INITIALIZATION_SCENE;
	r_initialization->userdata = nullptr;
	r_initialization->initialize = &initialize;
	r_initialization->deinitialize = &deinitialize;
	return 1;
}

} // extern "C"
