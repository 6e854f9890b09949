// What every library on this binding does at its entry point: load the
// interface and the built-in operations, register its classes at the scene
// level, unregister them and free the names on the way out.
#pragma once

#include "api.h"

namespace gdx {

// What a library adds; lives as long as the library (a static).
struct Library {
	void (*register_classes)() = nullptr;
	// The class reference for the editor's help (nullptr: none).
	void (*load_editor_help)() = nullptr;
};

// The body of a library's entry symbol: false (say nothing to load) when
// this Godot lacks part of the interface or a built-in operation.
GDExtensionBool init_library(GDExtensionInterfaceGetProcAddress get_proc_address, GDExtensionClassLibraryPtr library,
        GDExtensionInitialization *r_initialization, const Library *what);

} // namespace gdx
