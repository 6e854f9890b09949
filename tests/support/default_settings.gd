@tool
extends RefCounted
## The Editor Settings under dragimation/ at their defaults while a test run
## drives the editor, and the values found put back after it. The settings
## file is every editor's on the machine (and is saved when one quits), so a
## run must not start from what another run, or the user, left there.

const Settings := preload("res://addons/dragimation/editor/settings.gd")

var _found: Dictionary = {}


## Remembers every dragimation setting and sets it to its default.
func apply() -> void:
	for name: String in Settings.DEFINITIONS:
		_found[name] = Settings.value(name)
		Settings.set_value(name, Settings.DEFINITIONS[name][0])


## Puts back what apply() found.
func restore() -> void:
	for name: String in _found:
		Settings.set_value(name, _found[name])
