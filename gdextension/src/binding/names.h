// One cache of StringNames (and the empty String) that live from
// registration to deinit, so class and method info can point at them.
#pragma once

#include "builtins.h"

namespace gdx {

// A StringName for text that stays valid until free_names().
const void *name(const char *text);
const void *empty_string();
void free_names();

} // namespace gdx
