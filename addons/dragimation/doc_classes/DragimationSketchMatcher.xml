<?xml version="1.0" encoding="UTF-8" ?>
<class name="DragimationSketchMatcher" inherits="RefCounted" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://raw.githubusercontent.com/godotengine/godot/master/doc/class.xsd">
	<brief_description>
		Salient points and the Sketching match of a stroke to a motion path (Terra &amp; Metoyer, paper 4.1).
	</brief_description>
	<description>
		Finds the salient points of a screen-space curve (local minima and maxima in x and in y that are at least a threshold in pixels away from the curve on both sides before it turns again; an x and a y extremum closer than the threshold are one point) and matches a sketched stroke to a motion path: the salient points cut both curves into segments matched in order, and every point of the path takes the pen time of the stroke at the same normalized arc length inside the matching segment. [DragimationSketchPerformance] uses it; most users never call it directly.
		[b]Errors:[/b] a method that can fail returns an [enum Error] ([constant OK] on success) or, when it returns a value, an empty one; [method get_error_message] then says what went wrong. The message describes the last call only: every other call clears it first, so it is never an older call's.
	</description>
	<tutorials>
	</tutorials>
	<methods>
		<method name="find_salient_points">
			<return type="PackedInt32Array" />
			<param index="0" name="points" type="PackedVector2Array" />
			<param index="1" name="threshold" type="float" />
			<description>
				Indices into [param points], in order, of the curve's salient points for a prominence [param threshold] in pixels. The first and last points are never salient: they are the curve's ends. A threshold that is negative or not finite gives an empty list, with a message.
			</description>
		</method>
		<method name="get_error_message" qualifiers="const">
			<return type="String" />
			<description>
				What went wrong in the last call, or an empty string when it succeeded. Reading it does not clear it.
			</description>
		</method>
		<method name="match">
			<return type="PackedFloat64Array" />
			<param index="0" name="path_times" type="PackedFloat64Array" />
			<param index="1" name="path_points" type="PackedVector2Array" />
			<param index="2" name="path_salient" type="PackedInt32Array" />
			<param index="3" name="stroke_times" type="PackedFloat64Array" />
			<param index="4" name="stroke_points" type="PackedVector2Array" />
			<param index="5" name="stroke_salient" type="PackedInt32Array" />
			<description>
				For every point of the motion path ([param path_times] are source times), the pen time of the matching point of the stroke. Returns an empty array, with [method get_error_message] saying why, when the curves are not usable, a salient point index is negative or the salient point counts differ (the message then names both counts).
			</description>
		</method>
	</methods>
</class>
