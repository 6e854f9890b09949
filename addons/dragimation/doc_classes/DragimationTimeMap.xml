<?xml version="1.0" encoding="UTF-8" ?>
<class name="DragimationTimeMap" inherits="RefCounted" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://raw.githubusercontent.com/godotengine/godot/master/doc/class.xsd">
	<brief_description>
		A performance's time map: (source time, playback time) tuples.
	</brief_description>
	<description>
		Records the timing an animator acted (paper section 4.4). Tuples only move forward: a source time that goes back or a playback time that does not advance is refused. [method finalize] aligns playback to the first source time and covers the animation's whole range, so keys before the acted range stay and keys after it shift. Retiming moves each key to the playback time at which the performance reached it; an identity map leaves every key bit for bit. Saved as a Dictionary (and so JSON) with [method to_dictionary].
		[b]Errors:[/b] a method that can fail returns an [enum Error] ([constant OK] on success) or, when it returns a value, an empty one; [method get_error_message] then says what went wrong. The message describes the last call only: every other call clears it first, so it is never an older call's.
	</description>
	<tutorials>
	</tutorials>
	<methods>
		<method name="add">
			<return type="int" enum="Error" />
			<param index="0" name="source" type="float" />
			<param index="1" name="playback" type="float" />
			<description>
				Records a tuple. [constant ERR_INVALID_DATA] when it breaks the forward-only rule or is not finite.
			</description>
		</method>
		<method name="clear">
			<return type="void" />
			<description>
				Empties the map.
			</description>
		</method>
		<method name="finalize">
			<return type="int" enum="Error" />
			<param index="0" name="t0" type="float" />
			<param index="1" name="t1" type="float" />
			<param index="2" name="acting_speed" type="float" />
			<description>
				Finishes the map over the animation range [[param t0], [param t1]]. A performance acted at [param acting_speed] 0.5 (slow motion) gives a timing twice as fast; an acting speed outside 0.01 to 100 is refused with [constant ERR_INVALID_PARAMETER], an empty map or playback times that overflow with [constant ERR_INVALID_DATA].
			</description>
		</method>
		<method name="from_dictionary">
			<return type="int" enum="Error" />
			<param index="0" name="data" type="Dictionary" />
			<description>
				Reads a finalized map written by [method to_dictionary] (or parsed from its JSON). The schema is strict: [code]"format"[/code] exactly [code]"dragimation-time-map"[/code], [code]"version"[/code] exactly the number 1, [code]"source"[/code] and [code]"playback"[/code] lists of equal length holding only finite numbers (no strings, null, bools, lists or objects) with room in a 32-bit float (key times are stored as such), no negative playback time, source times non-decreasing and playback times strictly increasing. Anything else returns [constant ERR_INVALID_DATA] with a message naming the entry, and the map is left as it was.
			</description>
		</method>
		<method name="get_error_message" qualifiers="const">
			<return type="String" />
			<description>
				What went wrong in the last call, or an empty string when it succeeded. Reading it does not clear it.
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
				The first playback time at which the performance reached source time [param source]; NaN for NaN.
			</description>
		</method>
		<method name="fit_non_decreasing">
			<return type="PackedFloat64Array" />
			<param index="0" name="values" type="PackedFloat64Array" />
			<param index="1" name="at" type="PackedFloat64Array" />
			<description>
				The non-decreasing sequence nearest (least squares) to [param values], each shown at the time of the same index in [param at]: a performance's source times fitted so a shaky hand is neither ratcheted forward nor lost. Where values are pooled, they run linearly in time between the pooled blocks' centres instead of standing flat. Does not use or change the map. Empty, with a message, when the lists differ in size or hold a number that is not finite.
			</description>
		</method>
		<method name="retime_keys">
			<return type="PackedFloat64Array" />
			<param index="0" name="times" type="PackedFloat64Array" />
			<param index="1" name="min_separation" type="float" />
			<param index="2" name="relative_separation" type="float" />
			<param index="3" name="snap_step" type="float" />
			<description>
				New times for one track's keys (finite, strictly increasing). A key lands exactly where the map puts it unless that is closer to the previous key than the gap required there: [param min_separation] seconds (or the gap the keys had, if smaller) and at least [param relative_separation] times the time; only then is it pushed to the previous key plus that gap. With [param snap_step] above zero, keys snap to that step and a key that would share a frame moves to the next free one; a key the map leaves where it is stays there, unless the key before it lands within the gap required of it. Empty, with a message, on bad input.
			</description>
		</method>
		<method name="compose_after">
			<return type="int" enum="Error" />
			<param index="0" name="first_source" type="PackedFloat64Array" />
			<param index="1" name="first_playback" type="PackedFloat64Array" />
			<description>
				Replaces this finalized map, a timing applied after another (given by its finalized tuples), by the two composed: [method playback_at] of the result is this map's at the first's. A hold in either stays a hold.
			</description>
		</method>
		<method name="simplify">
			<return type="int" enum="Error" />
			<param index="0" name="tolerance" type="float" />
			<param index="1" name="quantum" type="float" />
			<description>
				Replaces this finalized map by as few of its tuples as keep [method playback_at] within [param tolerance] seconds of it at every source time (its first and last tuple, every hold's first and last, and every tuple whose playback equals its source are kept), their times rounded to multiples of [param quantum] seconds (a hold's source time excepted, and its playback times a hundred times finer; beside a steep stretch where that would leave [param tolerance], the source times ten times finer, again and again to ten thousand times, then not at all), the tuples chosen as they are rounded, every result checked against this map. What the kept timing stores.
			</description>
		</method>
		<method name="pack">
			<return type="String" />
			<param index="0" name="quantum" type="float" />
			<description>
				This finalized map packed exactly, in base64: its source times, then its playback times, each as a varint of (zigzag difference from the time before, in steps of its grid) * 4 + its grid (0, 1, 2: multiples of [param quantum] seconds, of a hundredth of it, of a ten thousandth), 7 for the time before repeated, or 3 followed by the time's 8 bytes. [method unpack] with the same [param quantum] reads every time back bit for bit. What format 4 of the kept timing stored, deflated (with the [param quantum] its maps are simplified to). Empty, with a message, when [param quantum] is not a positive number of seconds up to 1.
			</description>
		</method>
		<method name="unpack">
			<return type="int" enum="Error" />
			<param index="0" name="base64" type="String" />
			<param index="1" name="count" type="int" />
			<param index="2" name="quantum" type="float" />
			<description>
				Replaces this map by the finalized map of [param count] tuples that [param base64] (from [method pack] with the same [param quantum]) holds. Refused with ERR_INVALID_DATA and a message, the map unchanged, when it is not base64, ends early, has bytes left over, holds an unknown code, a time that is not finite, or times that are not a finalized map; with ERR_INVALID_PARAMETER when [param quantum] is not a positive number of seconds up to 1.
			</description>
		</method>
		<method name="pack_coded">
			<return type="String" />
			<param index="0" name="quantum" type="float" />
			<description>
				This finalized map coded exactly and compactly, in base64: its source times, then its playback times, arithmetic coded with adaptive probabilities; each time as its kind (on a grid of [param quantum] seconds or one of the four each ten times finer, the time before repeated, or raw) in the context of the kind before it, then on a grid the zigzag difference in its steps from the time before, raw the zigzag difference of its IEEE-754 bits from the time before's. [method unpack_coded] with the same [param quantum] reads every time back bit for bit. What the kept timing stores (formats 5 and 6). Empty, with a message, when [param quantum] is not a positive number of seconds up to 1.
			</description>
		</method>
		<method name="unpack_coded">
			<return type="int" enum="Error" />
			<param index="0" name="base64" type="String" />
			<param index="1" name="count" type="int" />
			<param index="2" name="quantum" type="float" />
			<description>
				Replaces this map by the finalized map of [param count] tuples that [param base64] (from [method pack_coded] with the same [param quantum]) holds. Refused with ERR_INVALID_DATA and a message, the map unchanged, when it is not base64, is too short for [param count] tuples, does not start as a coded timing does, ends early, has bytes left over, holds an unknown kind or length, a time that is not finite, or times that are not a finalized map; with ERR_INVALID_PARAMETER when [param quantum] is not a positive number of seconds up to 1.
			</description>
		</method>
		<method name="scale_in_handles">
			<return type="PackedFloat64Array" />
			<param index="0" name="old_times" type="PackedFloat64Array" />
			<param index="1" name="new_times" type="PackedFloat64Array" />
			<param index="2" name="offsets" type="PackedFloat64Array" />
			<description>
				Bezier in-handle time offsets scaled by how the spacing to the previous key changed. The three arrays must have one entry per key; otherwise empty, with a message.
			</description>
		</method>
		<method name="scale_out_handles">
			<return type="PackedFloat64Array" />
			<param index="0" name="old_times" type="PackedFloat64Array" />
			<param index="1" name="new_times" type="PackedFloat64Array" />
			<param index="2" name="offsets" type="PackedFloat64Array" />
			<description>
				Bezier out-handle time offsets scaled by how the spacing to the next key changed. The three arrays must have one entry per key; otherwise empty, with a message.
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
				The source time shown at playback time [param playback]; NaN for NaN.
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
