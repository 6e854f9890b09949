<?xml version="1.0" encoding="UTF-8" ?>
<class name="DragimationTimeMap" inherits="RefCounted" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://raw.githubusercontent.com/godotengine/godot/master/doc/class.xsd">
	<brief_description>
		A performance's time map: (source time, playback time) tuples.
	</brief_description>
	<description>
		Records the timing an animator acted (paper section 4.4). Tuples only move forward: a source time that goes back or a playback time that does not advance is refused. [method finalize] aligns playback to the first source time and covers the animation's whole range, so keys before the acted range stay and keys after it shift. Retiming moves each key to the playback time at which the performance reached it. Saved as a Dictionary (and so JSON) with [method to_dictionary].
	</description>
	<tutorials>
	</tutorials>
	<methods>
		<method name="add">
			<return type="bool" />
			<param index="0" name="source" type="float" />
			<param index="1" name="playback" type="float" />
			<description>
				Records a tuple; false (with [method get_error]) when it breaks the forward-only rule.
			</description>
		</method>
		<method name="clear">
			<return type="void" />
			<description>
				Empties the map.
			</description>
		</method>
		<method name="finalize">
			<return type="int" />
			<param index="0" name="t0" type="float" />
			<param index="1" name="t1" type="float" />
			<param index="2" name="acting_speed" type="float" />
			<description>
				Finishes the map over the animation range [[param t0], [param t1]]. A performance acted at [param acting_speed] 0.5 (slow motion) gives a timing twice as fast.
			</description>
		</method>
		<method name="from_dictionary">
			<return type="int" />
			<param index="0" name="data" type="Dictionary" />
			<description>
				Reads a finalized map written by [method to_dictionary]; anything else is refused with a message and the map is left as it was.
			</description>
		</method>
		<method name="get_error" qualifiers="const">
			<return type="String" />
			<description>
				Why the last call failed, or an empty string.
			</description>
		</method>
		<method name="get_playback" qualifiers="const">
			<return type="PackedFloat64Array" />
			<description>
				The playback times.
			</description>
		</method>
		<method name="get_source" qualifiers="const">
			<return type="PackedFloat64Array" />
			<description>
				The source times.
			</description>
		</method>
		<method name="is_finalized" qualifiers="const">
			<return type="bool" />
			<description>
				True once finalized (or read from a file).
			</description>
		</method>
		<method name="playback_at" qualifiers="const">
			<return type="float" />
			<param index="0" name="source" type="float" />
			<description>
				The first playback time at which the performance reached source time [param source].
			</description>
		</method>
		<method name="retime_keys">
			<return type="PackedFloat64Array" />
			<param index="0" name="times" type="PackedFloat64Array" />
			<param index="1" name="min_separation" type="float" />
			<param index="2" name="relative_separation" type="float" />
			<param index="3" name="snap_step" type="float" />
			<description>
				New times for one track's keys. No two keys end closer than [param min_separation] seconds (or [param relative_separation] times their time); with [param snap_step] above zero, keys snap to that step and a key that would share a frame moves to the next free one. Empty with [method get_error] on bad input.
			</description>
		</method>
		<method name="scale_in_handles" qualifiers="const">
			<return type="PackedFloat64Array" />
			<param index="0" name="old_times" type="PackedFloat64Array" />
			<param index="1" name="new_times" type="PackedFloat64Array" />
			<param index="2" name="offsets" type="PackedFloat64Array" />
			<description>
				Bezier in-handle time offsets scaled by how the spacing to the previous key changed.
			</description>
		</method>
		<method name="scale_out_handles" qualifiers="const">
			<return type="PackedFloat64Array" />
			<param index="0" name="old_times" type="PackedFloat64Array" />
			<param index="1" name="new_times" type="PackedFloat64Array" />
			<param index="2" name="offsets" type="PackedFloat64Array" />
			<description>
				Bezier out-handle time offsets scaled by how the spacing to the next key changed.
			</description>
		</method>
		<method name="size" qualifiers="const">
			<return type="int" />
			<description>
				How many tuples the map holds.
			</description>
		</method>
		<method name="source_at" qualifiers="const">
			<return type="float" />
			<param index="0" name="playback" type="float" />
			<description>
				The source time shown at playback time [param playback].
			</description>
		</method>
		<method name="to_dictionary" qualifiers="const">
			<return type="Dictionary" />
			<description>
				The map as [code]{"format": "dragimation-time-map", "version": 1, "source": [...], "playback": [...]}[/code].
			</description>
		</method>
	</methods>
</class>
