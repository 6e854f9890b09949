extends RefCounted
## Finds and ticks the rows of the dock's track list (editor/track_list.gd)
## the way a user sees and clicks them, for the tests; the list itself ships
## no such lookups.


## The item of the track with path path (and kind, when given) in list, or null.
static func item_for(list: Control, path: String, kind: String = "") -> TreeItem:
	var root: TreeItem = list.tree.get_root()
	for group: TreeItem in root.get_children() if root != null else []:
		for item: TreeItem in group.get_children():
			if item.get_text(0) == path and (kind.is_empty() or item.get_text(1) == kind):
				return item
	return null


## The paths of the rows checked in list, in track order, each once.
static func checked_paths(list: Control) -> PackedStringArray:
	var out: PackedStringArray = PackedStringArray()
	var root: TreeItem = list.tree.get_root()
	for group: TreeItem in root.get_children() if root != null else []:
		for item: TreeItem in group.get_children():
			if item.is_checked(0) and not item.get_text(0) in out:
				out.append(item.get_text(0))
	return out


## The group item of node (its path as the animation's tracks name it), or null.
static func group_for(list: Control, node: String) -> TreeItem:
	var root: TreeItem = list.tree.get_root()
	for group: TreeItem in root.get_children() if root != null else []:
		if group.get_text(0) == node:
			return group
	return null


## Checks or unchecks item as a click on its box does: the Tree flips the box
## and says the item was edited, which the list answers.
static func toggle(list: Control, item: TreeItem) -> void:
	item.set_checked(0, not item.is_checked(0))
	list._apply(item)
