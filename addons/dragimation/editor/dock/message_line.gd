@tool
extends Label
## A line of the dock that says something beside what it is about: what to
## do next (dim), a note, or a refusal (red). It wraps, and keeps room for
## its lines whether it says anything or not, so a message that comes or
## goes does not move the controls under the pointer; a longer one grows it.

## What a line says, by how it shows.
enum Kind { HINT, NOTE, ERROR }

const COLORS: Dictionary = {
	Kind.HINT: Color(1, 1, 1, 0.6),
	Kind.NOTE: Color(1, 1, 1, 0.9),
	Kind.ERROR: Color(1.0, 0.55, 0.5),
}

## How the line shows now.
var kind: Kind = Kind.HINT

var _lines: int = 2


## lines: how many lines of room the line keeps.
func _init(lines: int = 2) -> void:
	_lines = lines
	autowrap_mode = TextServer.AUTOWRAP_WORD_SMART
	custom_minimum_size = Vector2(160, 0)
	vertical_alignment = VERTICAL_ALIGNMENT_TOP


func _notification(what: int) -> void:
	if what in [NOTIFICATION_THEME_CHANGED, NOTIFICATION_ENTER_TREE]:
		var spacing: int = get_theme_constant(&"line_spacing")
		var box: float = get_theme_stylebox(&"normal").get_minimum_size().y
		custom_minimum_size.y = _lines * get_line_height() + (_lines - 1) * spacing + box


## Says line as kind ("" says nothing; the room stays); detail, when given,
## is the whole story, shown as the tooltip.
func say(line: String, how: Kind, detail: String = "") -> void:
	text = line
	kind = how
	modulate = COLORS[how]
	tooltip_text = detail if not detail.is_empty() else line
