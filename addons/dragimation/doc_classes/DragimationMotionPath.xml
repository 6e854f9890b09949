<?xml version="1.0" encoding="UTF-8" ?>
<class name="DragimationMotionPath" inherits="RefCounted" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://raw.githubusercontent.com/godotengine/godot/master/doc/class.xsd">
	<brief_description>
		A feature's motion path, resampled at regular arc-length spacing.
	</brief_description>
	<description>
		Built from dense (source time, screen position) samples of a feature. Resampling is spatial, not temporal (paper section 4.3): the smallest unit of the path is its spacing, and where the feature moves slowly the input samples inside one spacing are kept so no timing is lost. Optional smoothing (a near-Gaussian kernel of standard deviation sigma in arc-length units, three running-sum box passes, so its cost does not grow with sigma) changes only the positions used for projection, never the times.
		[b]Errors:[/b] a method that can fail returns an [enum Error] ([constant OK] on success) or, when it returns a value, an empty one; [method get_error_message] then says what went wrong. The message describes the last call only: every other call clears it first, so it is never an older call's.
	</description>
	<tutorials>
	</tutorials>
	<methods>
		<method name="arc_at_time" qualifiers="const">
			<return type="float" />
			<param index="0" name="time" type="float" />
			<description>
				The first arc length at which the path reaches source time [param time]. NaN for NaN.
			</description>
		</method>
		<method name="build_2d">
			<return type="int" enum="Error" />
			<param index="0" name="times" type="PackedFloat64Array" />
			<param index="1" name="points" type="PackedVector2Array" />
			<param index="2" name="spacing" type="float" />
			<param index="3" name="sigma" type="float" />
			<description>
				Builds the path from 2D samples (z = 0) at [param spacing] pixels of arc length, smoothed by [param sigma] (0: none) for projection. Times must be finite and non-decreasing; the path must have length. Returns [constant OK], or an error with [method get_error_message] saying why.
			</description>
		</method>
		<method name="get_arcs" qualifiers="const">
			<return type="PackedFloat64Array" />
			<description>
				The arc length of each resampled point.
			</description>
		</method>
		<method name="get_end_time" qualifiers="const">
			<return type="float" />
			<description>
				The source time at the end of the path.
			</description>
		</method>
		<method name="get_error_message" qualifiers="const">
			<return type="String" />
			<description>
				What went wrong in the last call, or an empty string when it succeeded. Reading it does not clear it.
			</description>
		</method>
		<method name="get_length" qualifiers="const">
			<return type="float" />
			<description>
				The path's arc length.
			</description>
		</method>
		<method name="get_points" qualifiers="const">
			<return type="PackedVector3Array" />
			<description>
				The resampled points.
			</description>
		</method>
		<method name="get_points_2d" qualifiers="const">
			<return type="PackedVector2Array" />
			<description>
				The resampled points as 2D (x, y).
			</description>
		</method>
		<method name="get_projection_points" qualifiers="const">
			<return type="PackedVector3Array" />
			<description>
				The points the drag projects onto: smoothed when sigma is above zero.
			</description>
		</method>
		<method name="get_sample_count" qualifiers="const">
			<return type="int" />
			<description>
				How many resampled points the path has.
			</description>
		</method>
		<method name="get_start_time" qualifiers="const">
			<return type="float" />
			<description>
				The source time at the start of the path.
			</description>
		</method>
		<method name="get_times" qualifiers="const">
			<return type="PackedFloat64Array" />
			<description>
				The source time of each resampled point.
			</description>
		</method>
		<method name="point_at" qualifiers="const">
			<return type="Vector3" />
			<param index="0" name="arc" type="float" />
			<description>
				The point at arc length [param arc]. NaN for NaN.
			</description>
		</method>
		<method name="time_at" qualifiers="const">
			<return type="float" />
			<param index="0" name="arc" type="float" />
			<description>
				The source time at arc length [param arc]. NaN for NaN.
			</description>
		</method>
	</methods>
</class>
