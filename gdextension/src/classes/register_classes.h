#pragma once

namespace dragimation {

// Registers every Dragimation class with Godot's ClassDB.
void register_classes();

} // namespace dragimation
