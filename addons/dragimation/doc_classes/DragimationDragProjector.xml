<?xml version="1.0" encoding="UTF-8" ?>
<class name="DragimationDragProjector" inherits="RefCounted" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://raw.githubusercontent.com/godotengine/godot/master/doc/class.xsd">
	<brief_description>
		Projects a dragged cursor onto a motion path (Dragimation, paper eq. 1).
	</brief_description>
	<description>
		Holds a screen-space motion path and the active point of a drag. Each cursor position is projected forward only along the path with Dragicevic's arc-length continuity metric D = sqrt(dx^2 + dy^2 + (k * arc distance)^2), which keeps the drag on its branch where the path crosses or folds; the projector then slides to the Euclidean closest point on that branch, so a cursor exactly on the path is followed without lag for any k. The cost of an event does not grow with the path's length.
		[b]Errors:[/b] a method that can fail returns an [enum Error] ([constant OK] on success) or, when it returns a value, an empty one; [method get_error_message] then says what went wrong. The message describes the last call only: every other call clears it first, so it is never an older call's.
	</description>
	<tutorials>
	</tutorials>
	<methods>
		<method name="begin">
			<return type="int" enum="Error" />
			<param index="0" name="press" type="Vector2" />
			<param index="1" name="radius" type="float" />
			<param index="2" name="start_time" type="float" />
			<description>
				Starts a drag at source time [param start_time] when [param press] lies within [param radius] pixels of the path's point there: [constant OK]. [constant FAILED] when the press is not near the feature, [constant ERR_UNCONFIGURED] without a path, [constant ERR_INVALID_PARAMETER] for a press, radius or time that is not a finite number or a negative radius. Ends any drag in progress first; the new drag's record ([method fit_times], [method raw_times]) starts with the press.
			</description>
		</method>
		<method name="end">
			<return type="void" />
			<description>
				Ends the drag.
			</description>
		</method>
		<method name="get_active_arc" qualifiers="const">
			<return type="float" />
			<description>
				The arc length the drag has reached.
			</description>
		</method>
		<method name="get_active_point" qualifiers="const">
			<return type="Vector2" />
			<description>
				The point on the path the drag has reached.
			</description>
		</method>
		<method name="get_active_time" qualifiers="const">
			<return type="float" />
			<description>
				The source time the drag has reached.
			</description>
		</method>
		<method name="fit_times" qualifiers="const">
			<return type="PackedFloat64Array" />
			<param index="0" name="band" type="float" />
			<param index="1" name="times" type="PackedFloat64Array" />
			<param index="2" name="trend" type="float" />
			<description>
				Fits the drag recorded since [method begin] (the press and every cursor given to [method move], each with the arc length its projection reached) to the path once it is over: the non-decreasing assignment of every cursor event to a point of the path that minimises the summed squared distances, searched within [param band] pixels of arc around each event's live arc length (the press is fixed where it started), each then refined onto the segments beside its point. Returns the source time of every recorded event; where the hand rounds off a turn of a path whose way back runs close to its way out, the turn lands where the hand turned. Returns the live arcs' times when the drag does not fit (a value is not finite, over 8 million cells), and an empty array when no path is set. With a fit rounding ([method set_fit_rounding]), an event whose neighbours (4 events either side) lie on average more than 2 pixels off the path on one side (a cut corner, not a shake) costs its distance to the path or to the path smoothed by the rounding at the same sample, whichever is nearer, so a hand that cuts a cusp is timed where it rounds it.
				Then, when [param trend] is over 0 and the cursors shake (the jitter measured from their second differences is over 1 square pixel per axis: a steady hand or a mouse's whole-pixel steps are left as they are), the source times are smoothed over the events' [param times] (seconds, strictly increasing, one per recorded event) by an l1 trend filter: source time against playback time becomes piecewise linear, with as few changes of pace as the jitter allows, each change costing [param trend] times the jitter's variance (as seconds of source time at the path's typical speed). Each stretch between rests (intervals over 2.5 usual ones) is filtered on its own; the press and the last event keep their times. With [param times] of another size, or not increasing, the fitted times stand unsmoothed.
			</description>
		</method>
		<method name="get_error_message" qualifiers="const">
			<return type="String" />
			<description>
				What went wrong in the last call, or an empty string when it succeeded. Reading it does not clear it.
			</description>
		</method>
		<method name="get_direction_weight" qualifiers="const">
			<return type="float" />
			<description>
				The weight of the cursor's direction in the branch choice, in pixels.
			</description>
		</method>
		<method name="get_fit_rounding" qualifiers="const">
			<return type="float" />
			<description>
				How far (pixels of arc) [method fit_times] rounds the path's cusps off (0: not at all).
			</description>
		</method>
		<method name="get_hysteresis" qualifiers="const">
			<return type="float" />
			<description>
				How far (pixels of arc) the raw projection may fall behind the active point.
			</description>
		</method>
		<method name="get_k" qualifiers="const">
			<return type="float" />
			<description>
				The weight of the arc-length term.
			</description>
		</method>
		<method name="get_points_2d" qualifiers="const">
			<return type="PackedVector2Array" />
			<description>
				The screen path's points.
			</description>
		</method>
		<method name="get_sample_count" qualifiers="const">
			<return type="int" />
			<description>
				How many points the screen path has.
			</description>
		</method>
		<method name="is_active" qualifiers="const">
			<return type="bool" />
			<description>
				True while a drag is in progress.
			</description>
		</method>
		<method name="move">
			<return type="float" />
			<param index="0" name="cursor" type="Vector2" />
			<description>
				Projects a cursor motion and records it for [method fit_times] and [method raw_times] (while a drag is in progress). Returns the source time the drag has reached (it only moves forward; see also [method get_active_arc]).
			</description>
		</method>
		<method name="raw_times" qualifiers="const">
			<return type="PackedFloat64Array" />
			<description>
				For every event recorded since [method begin], the source time of its raw projection: the closest point of the path to its cursor within the hysteresis window behind the point that event reached (see [method set_hysteresis]), which jitter does not ratchet forward; the press keeps its own. Worked out when asked, from each event's cursor and the point it reached, so a drag that does not use them does not pay for them. Empty when no path is set.
			</description>
		</method>
		<method name="set_direction_weight">
			<return type="int" enum="Error" />
			<param index="0" name="pixels" type="float" />
			<description>
				Weighs the cursor's direction (over its last 12 pixels of motion) in the branch choice: a segment running against it costs as much as being [param pixels] away from it (0, the default: off). Turned on during a drag, the direction is that of the motion from then on. A value outside 0 to 1e6 (or not a number) is refused with [constant ERR_INVALID_PARAMETER] and the weight stays as it was.
			</description>
		</method>
		<method name="set_fit_rounding">
			<return type="int" enum="Error" />
			<param index="0" name="pixels" type="float" />
			<description>
				Sets how far (pixels of arc, Gaussian sigma) [method fit_times] rounds the path's cusps off for a hand that cuts corners (0, the default: the path alone). Takes effect at the next [method set_path_2d], which builds the rounded copy. A value outside 0 to 1e6 (or not a number) is refused with [constant ERR_INVALID_PARAMETER] and the rounding stays as it was.
			</description>
		</method>
		<method name="set_hysteresis">
			<return type="int" enum="Error" />
			<param index="0" name="pixels" type="float" />
			<description>
				How far (pixels of arc) behind the forward-only active point the raw projection ([method raw_times]) may fall (24 by default): the Euclidean closest point within that window, which jitter does not ratchet forward. A value outside 0 to 1e6 (or not a number) is refused with [constant ERR_INVALID_PARAMETER] and the window stays as it was.
			</description>
		</method>
		<method name="set_k">
			<return type="int" enum="Error" />
			<param index="0" name="k" type="float" />
			<description>
				Sets the arc-length weight k of eq. 1 (0 to 1000; 0.5 by default). Anything else (negative, NaN, infinite, larger) is refused with [constant ERR_INVALID_PARAMETER] and k stays as it was.
			</description>
		</method>
		<method name="set_path_2d">
			<return type="int" enum="Error" />
			<param index="0" name="times" type="PackedFloat64Array" />
			<param index="1" name="points" type="PackedVector2Array" />
			<param index="2" name="spacing" type="float" />
			<param index="3" name="sigma" type="float" />
			<description>
				Sets the path from the feature's screen positions and their source times. Returns [constant OK], or an error with [method get_error_message] saying why. Ends any drag in progress and forgets the recorded one.
			</description>
		</method>
	</methods>
</class>
