@tool
extends RefCounted
## Dragimation's editor settings, under dragimation/ in Editor Settings.
## Defaults follow the paper (k = 0.5).

## The values of time_tracks.
enum TimeTracks { ALL, FEATURE, CHECKED }

const PREFIX: String = "dragimation/"
## name -> [default, type, hint, hint string]
const DEFINITIONS: Dictionary = {
	"k": [0.5, TYPE_FLOAT, PROPERTY_HINT_RANGE, "0,4,0.05"],
	"smoothing_sigma_px": [0.0, TYPE_FLOAT, PROPERTY_HINT_RANGE, "0,64,0.5,suffix:px"],
	"proximity_radius_px": [24.0, TYPE_FLOAT, PROPERTY_HINT_RANGE, "4,128,1,suffix:px"],
	"acting_speed": [1.0, TYPE_FLOAT, PROPERTY_HINT_RANGE, "0.1,2,0.05"],
	# Sketching: how far (px) the curve must come back along x or y around an
	# extremum for it to be a salient point.
	"sketch_threshold_px": [10.0, TYPE_FLOAT, PROPERTY_HINT_RANGE, "1,100,0.5,suffix:px"],
	"snap_to_frames": [false, TYPE_BOOL, PROPERTY_HINT_NONE, ""],
	"path_color": [Color(1.0, 0.55, 0.1), TYPE_COLOR, PROPERTY_HINT_NONE, ""],
	# Which tracks a timing retimes: every track of the clip (0), only the
	# feature's, the node or bone and what hangs below it (1), or those
	# checked in the dock's list, remembered per clip (2).
	"time_tracks":
	[0, TYPE_INT, PROPERTY_HINT_ENUM, "All tracks,The feature's tracks,Checked tracks"],
	"keep_loop_length": [true, TYPE_BOOL, PROPERTY_HINT_NONE, ""],
	"keep_inbetweens": [false, TYPE_BOOL, PROPERTY_HINT_NONE, ""],
	# How far (source seconds) the acted timing may depart from the
	# interpolation before an in-between key is added.
	"inbetween_tolerance_s": [0.02, TYPE_FLOAT, PROPERTY_HINT_RANGE, "0,0.5,0.005,suffix:s"],
}


## Adds the settings that are missing, with their defaults and hints.
static func register(settings: EditorSettings) -> void:
	for name: String in DEFINITIONS:
		var definition: Array = DEFINITIONS[name]
		var path: String = PREFIX + name
		if not settings.has_setting(path):
			settings.set_setting(path, definition[0])
		settings.set_initial_value(path, definition[0], false)
		settings.add_property_info(
			{
				"name": path,
				"type": definition[1],
				"hint": definition[2],
				"hint_string": definition[3]
			}
		)


## The value of setting name (without the prefix), or its default.
static func value(name: String) -> Variant:
	var settings: EditorSettings = EditorInterface.get_editor_settings()
	var path: String = PREFIX + name
	if settings != null and settings.has_setting(path):
		return settings.get_setting(path)
	return DEFINITIONS[name][0]


## Sets setting name (without the prefix); ignored outside the editor.
static func set_value(name: String, to: Variant) -> void:
	var settings: EditorSettings = EditorInterface.get_editor_settings()
	if settings != null:
		settings.set_setting(PREFIX + name, to)
