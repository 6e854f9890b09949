// The library's entry point: the product's classes, and their class
// reference for the editor's help.
#include "api.h"
#include "library.h"

#include "../classes/register_classes.h"
#include "doc_classes.gen.h"

namespace {

// So F1 in the editor explains each class.
void load_editor_help() {
	if (gdx::api.editor_help_load_xml == nullptr) {
		return;
	}
	for (const auto &doc : dragimation::kDocClasses) {
		gdx::api.editor_help_load_xml(doc.xml, static_cast<GDExtensionInt>(doc.size));
	}
}

const gdx::Library kLibrary{&dragimation::register_classes, &load_editor_help};

} // namespace

extern "C" {

#if defined(_WIN32)
__declspec(dllexport)
#else
__attribute__((visibility("default")))
#endif
        GDExtensionBool dragimation_library_init(GDExtensionInterfaceGetProcAddress get_proc_address, GDExtensionClassLibraryPtr library,
                GDExtensionInitialization *r_initialization) {
	return gdx::init_library(get_proc_address, library, r_initialization, &kLibrary);
}

} // extern "C"
