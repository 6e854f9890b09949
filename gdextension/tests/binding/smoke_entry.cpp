// The entry point of the binding's test library: it registers only
// DragimationSmoke, which tests/binding/test_smoke.gd loads at run time. The
// product library (binding/entry.cpp) never registers it.
#include "binding/classdb.h"
#include "binding/library.h"
#include "smoke_class.h"

namespace {

void register_smoke() {
	gdx::register_class<dragimation::SmokeClass>("DragimationSmoke");
}

const gdx::Library kLibrary{&register_smoke, nullptr};

} // namespace

extern "C" {

__attribute__((visibility("default"))) GDExtensionBool dragimation_smoke_init(GDExtensionInterfaceGetProcAddress get_proc_address,
        GDExtensionClassLibraryPtr library, GDExtensionInitialization *r_initialization) {
	return gdx::init_library(get_proc_address, library, r_initialization, &kLibrary);
}

} // extern "C"
