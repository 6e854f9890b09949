#include "api.h"

#include <cstdio>

namespace gdx {

Api api;

bool load_api(GDExtensionInterfaceGetProcAddress get_proc_address, GDExtensionClassLibraryPtr library) {
	api.library = library;
	bool ok = true;
	// The print function itself may be the one missing, so report on stderr.
#define GDX_LOAD(name, type)                                                                                                               \
	api.name = reinterpret_cast<type>(reinterpret_cast<void *>(get_proc_address(#name)));                                                  \
	if (api.name == nullptr) {                                                                                                             \
		std::fprintf(stderr, "Dragimation: this Godot lacks the GDExtension function '%s'\n", #name);                                      \
		ok = false;                                                                                                                        \
	}
	GDX_API_FUNCTIONS(GDX_LOAD)
#undef GDX_LOAD
	api.editor_help_load_xml = reinterpret_cast<void (*)(const char *, GDExtensionInt)>(
	        reinterpret_cast<void *>(get_proc_address("editor_help_load_xml_from_utf8_chars_and_len")));
	return ok;
}

void print_error(const char *message, const char *function, const char *file, int line) {
	if (api.print_error != nullptr) {
		api.print_error(message, function, file, line, 0);
	} else {
		std::fprintf(stderr, "Dragimation: %s\n", message);
	}
}

} // namespace gdx
