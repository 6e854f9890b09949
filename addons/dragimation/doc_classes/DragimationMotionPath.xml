<?xml version="1.0" encoding="UTF-8" ?>
<class name="DragimationMotionPath" inherits="RefCounted" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="https://raw.githubusercontent.com/godotengine/godot/master/doc/class.xsd">
	<brief_description>
		A feature's motion path, resampled at regular arc-length spacing.
	</brief_description>
	<description>
		Built from dense (source time, position) samples of a feature, 2D or 3D. Resampling is spatial, not temporal (paper section 4.3): the smallest unit of the path is its spacing, and where the feature moves slowly the input samples inside one spacing are kept so no timing is lost. Optional Gaussian smoothing (sigma in arc-length units) changes only the positions used for projection, never the times.
	</description>
	<tutorials>
	</tutorials>
	<methods>
		<method name="arc_at_time" qualifiers="const">
			<return type="float" />
			<param index="0" name="time" type="float" />
			<description>
				The first arc length at which the path reaches source time [param time].
			</description>
		</method>
		<method name="build">
			<return type="int" />
			<param index="0" name="times" type="PackedFloat64Array" />
			<param index="1" name="points" type="PackedVector3Array" />
			<param index="2" name="spacing" type="float" />
			<param index="3" name="sigma" type="float" />
			<description>
				Builds the path from samples. Times must be finite and non-decreasing; the path must have length. Returns [constant OK] or an error code with [method get_error] saying why.
			</description>
		</method>
		<method name="build_2d">
			<return type="int" />
			<param index="0" name="times" type="PackedFloat64Array" />
			<param index="1" name="points" type="PackedVector2Array" />
			<param index="2" name="spacing" type="float" />
			<param index="3" name="sigma" type="float" />
			<description>
				Like [method build] for 2D positions.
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
		<method name="get_error" qualifiers="const">
			<return type="String" />
			<description>
				Why the last build failed, or an empty string.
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
				The point at arc length [param arc].
			</description>
		</method>
		<method name="time_at" qualifiers="const">
			<return type="float" />
			<param index="0" name="arc" type="float" />
			<description>
				The source time at arc length [param arc].
			</description>
		</method>
	</methods>
</class>
