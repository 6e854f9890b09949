extends RefCounted
## Finds and ticks the rows of the dock's track list (editor/track_list.gd)
## the way a user sees and clicks them, for the tests; the list itself ships
## no such lookups.


## The item of track path path in list, or null.
static func item_for(list: Control, path: String) -> TreeItem:
	var root: TreeItem = list.tree.get_root()
	for group: TreeItem in root.get_children() if root != null else []:
		for item: TreeItem in group.get_children():
			if item.get_metadata(0) == path:
				return item
	return null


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
