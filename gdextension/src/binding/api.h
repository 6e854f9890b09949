// The Godot functions the binding uses, loaded once at entry. Each is chosen
// by the version it appeared in (see compatibility_minimum in the
// .gdextension file): asking for a missing one prints an engine error.
#pragma once

#include <gdextension_interface.h>

namespace gdx {

#define GDX_API_FUNCTIONS(X)                                                                                                               \
	X(get_godot_version, GDExtensionInterfaceGetGodotVersion)                                                                              \
	X(mem_alloc, GDExtensionInterfaceMemAlloc)                                                                                             \
	X(mem_free, GDExtensionInterfaceMemFree)                                                                                               \
	X(print_error, GDExtensionInterfacePrintError)                                                                                         \
	X(variant_new_copy, GDExtensionInterfaceVariantNewCopy)                                                                                \
	X(variant_new_nil, GDExtensionInterfaceVariantNewNil)                                                                                  \
	X(variant_destroy, GDExtensionInterfaceVariantDestroy)                                                                                 \
	X(variant_get_type, GDExtensionInterfaceVariantGetType)                                                                                \
	X(variant_can_convert_strict, GDExtensionInterfaceVariantCanConvertStrict)                                                             \
	X(variant_construct, GDExtensionInterfaceVariantConstruct)                                                                             \
	X(get_variant_from_type_constructor, GDExtensionInterfaceGetVariantFromTypeConstructor)                                                \
	X(get_variant_to_type_constructor, GDExtensionInterfaceGetVariantToTypeConstructor)                                                    \
	X(variant_get_ptr_constructor, GDExtensionInterfaceVariantGetPtrConstructor)                                                           \
	X(variant_get_ptr_destructor, GDExtensionInterfaceVariantGetPtrDestructor)                                                             \
	X(variant_get_ptr_builtin_method, GDExtensionInterfaceVariantGetPtrBuiltinMethod)                                                      \
	X(string_new_with_utf8_chars_and_len2, GDExtensionInterfaceStringNewWithUtf8CharsAndLen2)                                              \
	X(string_to_utf8_chars, GDExtensionInterfaceStringToUtf8Chars)                                                                         \
	X(string_name_new_with_utf8_chars, GDExtensionInterfaceStringNameNewWithUtf8Chars)                                                     \
	X(packed_float64_array_operator_index, GDExtensionInterfacePackedFloat64ArrayOperatorIndex)                                            \
	X(packed_float64_array_operator_index_const, GDExtensionInterfacePackedFloat64ArrayOperatorIndexConst)                                 \
	X(packed_float32_array_operator_index, GDExtensionInterfacePackedFloat32ArrayOperatorIndex)                                            \
	X(packed_float32_array_operator_index_const, GDExtensionInterfacePackedFloat32ArrayOperatorIndexConst)                                 \
	X(packed_int32_array_operator_index, GDExtensionInterfacePackedInt32ArrayOperatorIndex)                                                \
	X(packed_int32_array_operator_index_const, GDExtensionInterfacePackedInt32ArrayOperatorIndexConst)                                     \
	X(packed_vector2_array_operator_index, GDExtensionInterfacePackedVector2ArrayOperatorIndex)                                            \
	X(packed_vector2_array_operator_index_const, GDExtensionInterfacePackedVector2ArrayOperatorIndexConst)                                 \
	X(packed_vector3_array_operator_index, GDExtensionInterfacePackedVector3ArrayOperatorIndex)                                            \
	X(packed_vector3_array_operator_index_const, GDExtensionInterfacePackedVector3ArrayOperatorIndexConst)                                 \
	X(array_operator_index_const, GDExtensionInterfaceArrayOperatorIndexConst)                                                             \
	X(dictionary_operator_index, GDExtensionInterfaceDictionaryOperatorIndex)                                                              \
	X(dictionary_operator_index_const, GDExtensionInterfaceDictionaryOperatorIndexConst)                                                   \
	X(object_set_instance, GDExtensionInterfaceObjectSetInstance)                                                                          \
	X(object_cast_to, GDExtensionInterfaceObjectCastTo)                                                                                    \
	X(object_method_bind_ptrcall, GDExtensionInterfaceObjectMethodBindPtrcall)                                                             \
	X(classdb_get_class_tag, GDExtensionInterfaceClassdbGetClassTag)                                                                       \
	X(classdb_get_method_bind, GDExtensionInterfaceClassdbGetMethodBind)                                                                   \
	X(classdb_construct_object2, GDExtensionInterfaceClassdbConstructObject2)                                                              \
	X(classdb_register_extension_class4, GDExtensionInterfaceClassdbRegisterExtensionClass4)                                               \
	X(classdb_register_extension_class_method, GDExtensionInterfaceClassdbRegisterExtensionClassMethod)                                    \
	X(classdb_unregister_extension_class, GDExtensionInterfaceClassdbUnregisterExtensionClass)

struct Api {
#define GDX_DECLARE(name, type) type name = nullptr;
	GDX_API_FUNCTIONS(GDX_DECLARE)
#undef GDX_DECLARE
	GDExtensionClassLibraryPtr library = nullptr;
	// Only in editor builds: looked up on its own, and may stay null.
	// (Our own type: the header names this one GDExtensionsInterface..., a typo
	// that may be fixed.)
	void (*editor_help_load_xml)(const char *data, GDExtensionInt size) = nullptr;
};

extern Api api;

// Loads every function; false (after printing which one) if any is missing.
bool load_api(GDExtensionInterfaceGetProcAddress get_proc_address, GDExtensionClassLibraryPtr library);

void print_error(const char *message, const char *function, const char *file, int line);

} // namespace gdx
