<?xml version="1.0" encoding="UTF-8" ?>
<class name="DragimationTrackKeys" inherits="RefCounted" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://raw.githubusercontent.com/godotengine/godot/master/doc/class.xsd">
	<brief_description>
		An [Animation] track's key times read, compared and rewritten in one call per track.
	</brief_description>
	<description>
		What [DragimationRetimer] does to every key of a track, done natively: it calls the [Animation]'s own methods ([method Animation.track_get_key_time], [method Animation.track_remove_key], [method Animation.track_insert_key]...) once per key, where a script would make one call from GDScript to the engine per key. Key times are read and written as the 64-bit floats the animation holds, so a retime reverts exactly. Most users never call it directly.
		[b]Errors:[/b] a method that can fail returns an [enum Error] ([constant OK] on success) or, when it returns a value, an empty one; [method get_error_message] then says what went wrong (no [Animation] given, no such track, a count that does not match the track's). The message describes the last call only: every other call clears it first, so it is never an older call's.
	</description>
	<tutorials>
	</tutorials>
	<methods>
		<method name="first_close_key">
			<return type="int" />
			<param index="0" name="times" type="PackedFloat64Array" />
			<description>
				The first index of [param times] whose time Godot would take for the one before it when inserting a key ([method @GlobalScope.is_equal_approx] of the two), or [code]-1[/code] when no two neighbours are that close.
			</description>
		</method>
		<method name="first_moved_key">
			<return type="int" />
			<param index="0" name="animation" type="Object" />
			<param index="1" name="track" type="int" />
			<param index="2" name="times" type="PackedFloat64Array" />
			<description>
				[code]-1[/code] when the keys of [param track] of [param animation] are exactly at [param times] (as many keys, each time equal); otherwise the first key that differs (the shorter count when only the counts differ). [code]0[/code], with a message, when [param animation] is not an [Animation] or has no such track.
			</description>
		</method>
		<method name="get_error_message" qualifiers="const">
			<return type="String" />
			<description>
				What went wrong in the last call, or an empty string when it succeeded. Reading it does not clear it.
			</description>
		</method>
		<method name="get_times">
			<return type="PackedFloat64Array" />
			<param index="0" name="animation" type="Object" />
			<param index="1" name="track" type="int" />
			<description>
				The time of every key of [param track] of [param animation], in order. Empty, with a message, when [param animation] is not an [Animation] or has no such track.
			</description>
		</method>
		<method name="rebuild">
			<return type="int" enum="Error" />
			<param index="0" name="animation" type="Object" />
			<param index="1" name="track" type="int" />
			<param index="2" name="times" type="PackedFloat64Array" />
			<param index="3" name="values" type="Array" />
			<description>
				Moves every key of [param track] to [param times] (one per key, in the keys' order, increasing and apart): each key's value and transition are read, every key is removed from the last, and each is inserted again at its new time. [param values], when not empty, are the keys' values instead of those the track holds (a bezier track's keys with their handles moved). Refused with nothing written when [param animation] is not an [Animation], has no such track, or [param times] or [param values] do not have one entry per key; [constant ERR_INVALID_DATA] when an inserted key was taken for the one before it (times closer than [method first_close_key] allows), after every key was written. [Animation] emits [signal Resource.changed] at every key removed and inserted: block its signals around a rebuild of many keys and emit it once after.
			</description>
		</method>
	</methods>
</class>
