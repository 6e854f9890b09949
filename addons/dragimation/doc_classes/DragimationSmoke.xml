<?xml version="1.0" encoding="UTF-8" ?>
<class name="DragimationSmoke" inherits="RefCounted" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://raw.githubusercontent.com/godotengine/godot/master/doc/class.xsd">
	<brief_description>
		Checks that the Dragimation native library works.
	</brief_description>
	<description>
		A small class that echoes every value type the extension's binding converts, through both typed and dynamic calls. It has no use in a game; the tests call it.
	</description>
	<tutorials>
	</tutorials>
	<methods>
		<method name="add">
			<return type="float" />
			<param index="0" name="a" type="float" />
			<param index="1" name="b" type="float" />
			<description>
				Returns [param a] + [param b].
			</description>
		</method>
		<method name="describe">
			<return type="Dictionary" />
			<param index="0" name="input" type="Dictionary" />
			<description>
				Reads the number array at key [code]values[/code] of [param input] and returns its count and sum.
			</description>
		</method>
		<method name="get_calls" qualifiers="const">
			<return type="int" />
			<description>
				How many calls this object has answered.
			</description>
		</method>
		<method name="greet">
			<return type="String" />
			<param index="0" name="who" type="String" />
			<description>
				Returns a greeting for [param who].
			</description>
		</method>
		<method name="halves">
			<return type="PackedFloat32Array" />
			<param index="0" name="values" type="PackedFloat32Array" />
			<description>
				Returns [param values] each halved.
			</description>
		</method>
		<method name="lifted">
			<return type="PackedVector3Array" />
			<param index="0" name="values" type="PackedVector3Array" />
			<param index="1" name="dz" type="float" />
			<description>
				Returns [param values] with [param dz] added to z.
			</description>
		</method>
		<method name="name_text">
			<return type="String" />
			<param index="0" name="name" type="StringName" />
			<description>
				Returns [param name] as a String.
			</description>
		</method>
		<method name="negate">
			<return type="bool" />
			<param index="0" name="value" type="bool" />
			<description>
				Returns the opposite of [param value].
			</description>
		</method>
		<method name="reversed">
			<return type="PackedInt32Array" />
			<param index="0" name="values" type="PackedInt32Array" />
			<description>
				Returns [param values] in reverse order.
			</description>
		</method>
		<method name="scaled">
			<return type="PackedFloat64Array" />
			<param index="0" name="values" type="PackedFloat64Array" />
			<param index="1" name="factor" type="float" />
			<description>
				Returns [param values] each multiplied by [param factor].
			</description>
		</method>
		<method name="swapped">
			<return type="PackedVector2Array" />
			<param index="0" name="values" type="PackedVector2Array" />
			<description>
				Returns [param values] with x and y swapped.
			</description>
		</method>
		<method name="twice">
			<return type="int" />
			<param index="0" name="n" type="int" />
			<description>
				Returns 2 * [param n].
			</description>
		</method>
	</methods>
</class>
