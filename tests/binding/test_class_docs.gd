extends "res://tests/runner/test_case.gd"
## Every class the extension registers, and every method of it, has an entry
## in the class reference XML the editor's help loads.

const DOCS: String = "res://addons/dragimation/doc_classes"
## Registered by the binding's test library (test_smoke.gd), never shipped.
const TEST_ONLY: Array[StringName] = [&"DragimationSmoke"]


func test_every_registered_class_and_method_is_documented() -> void:
	var classes: PackedStringArray = PackedStringArray()
	for name: String in ClassDB.get_class_list():
		if (
			name.begins_with("Dragimation")
			and ClassDB.class_get_api_type(name) == ClassDB.API_EXTENSION
			and not StringName(name) in TEST_ONLY
		):
			classes.append(name)
	assert_gt(classes.size(), 3, "the extension's classes are registered")
	for name: String in classes:
		var path: String = DOCS.path_join(name + ".xml")
		assert_true(FileAccess.file_exists(path), "%s has a class reference" % name)
		var documented: Dictionary = _documented_methods(path)
		assert_true(documented.get("#brief", false), "%s has a brief description" % name)
		for method: Dictionary in ClassDB.class_get_method_list(name, true):
			assert_has(documented, method.name, "%s.%s is documented" % [name, method.name])
			if documented.has(method.name):
				assert_eq(
					documented[method.name],
					method.args.size(),
					"%s.%s parameters" % [name, method.name]
				)


func test_every_documented_method_exists() -> void:
	for file: String in DirAccess.get_files_at(DOCS):
		var name: String = file.get_basename()
		assert_true(ClassDB.class_exists(name), "%s is a registered class" % name)
		for method: String in _documented_methods(DOCS.path_join(file)):
			if not method.begins_with("#"):
				assert_true(
					ClassDB.class_has_method(name, method, true), "%s.%s exists" % [name, method]
				)


# Method name -> parameter count, plus "#brief" when the brief is not empty.
func _documented_methods(path: String) -> Dictionary:
	var out: Dictionary = {}
	var parser: XMLParser = XMLParser.new()
	if parser.open(path) != OK:
		return out
	var method: String = ""
	var in_brief: bool = false
	while parser.read() == OK:
		match parser.get_node_type():
			XMLParser.NODE_ELEMENT:
				match parser.get_node_name():
					"method":
						method = parser.get_named_attribute_value("name")
						out[method] = 0
					"param":
						out[method] += 1
					"brief_description":
						in_brief = true
			XMLParser.NODE_TEXT:
				if in_brief and not parser.get_node_data().strip_edges().is_empty():
					out["#brief"] = true
			XMLParser.NODE_ELEMENT_END:
				if parser.get_node_name() == "brief_description":
					in_brief = false
	return out
