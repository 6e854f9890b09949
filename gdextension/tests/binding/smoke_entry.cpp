// The entry point of the binding's test library: it registers only
// DragimationSmoke, which tests/binding/test_smoke.gd loads at run time. The
// product library (binding/entry.cpp) never registers it.
#include "binding/api.h"
#include "binding/builtins.h"
#include "binding/classdb.h"
#include "binding/names.h"
#include "smoke_class.h"

namespace {

bool g_registered = false;

void initialize(void *, GDExtensionInitializationLevel level) {
	if (level != GDEXTENSION_INITIALIZATION_SCENE) {
		return;
	}
	gdx::register_class<dragimation::SmokeClass>("DragimationSmoke");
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

__attribute__((visibility("default"))) GDExtensionBool dragimation_smoke_init(GDExtensionInterfaceGetProcAddress get_proc_address,
        GDExtensionClassLibraryPtr library, GDExtensionInitialization *r_initialization) {
	if (!gdx::load_api(get_proc_address, library) || !gdx::load_builtins()) {
		return 0;
	}
	r_initialization->minimum_initialization_level = GDEXTENSION_INITIALIZATION_SCENE;
	r_initialization->userdata = nullptr;
	r_initialization->initialize = &initialize;
	r_initialization->deinitialize = &deinitialize;
	return 1;
}

} // extern "C"
