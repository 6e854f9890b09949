#include "library.h"

#include "builtins.h"
#include "classdb.h"
#include "names.h"

namespace gdx {

namespace {

bool g_registered = false;

void initialize(void *userdata, GDExtensionInitializationLevel level) {
	const Library *what = static_cast<const Library *>(userdata);
	if (level == GDEXTENSION_INITIALIZATION_EDITOR) {
		if (what->load_editor_help != nullptr) {
			what->load_editor_help();
		}
		return;
	}
	if (level != GDEXTENSION_INITIALIZATION_SCENE) {
		return;
	}
	what->register_classes();
	g_registered = true;
}

void deinitialize(void *, GDExtensionInitializationLevel level) {
	if (level != GDEXTENSION_INITIALIZATION_SCENE || !g_registered) {
		return;
	}
	unregister_classes();
	free_names();
	g_registered = false;
}

} // namespace

GDExtensionBool init_library(GDExtensionInterfaceGetProcAddress get_proc_address, GDExtensionClassLibraryPtr library,
        GDExtensionInitialization *r_initialization, const Library *what) {
	if (!load_api(get_proc_address, library)) {
		return 0;
	}
	if (!load_builtins()) {
		print_error("Dragimation: a built-in type operation is missing from this Godot", __func__, __FILE__, __LINE__);
		return 0;
	}
	r_initialization->minimum_initialization_level = GDEXTENSION_INITIALIZATION_SCENE;
	// The engine hands it back to initialize; it is never written through.
	r_initialization->userdata = const_cast<Library *>(what);
	r_initialization->initialize = &initialize;
	r_initialization->deinitialize = &deinitialize;
	return 1;
}

} // namespace gdx
