extends RefCounted
## One timing as the kept timing lists it (DragimationTiming.passes), oldest
## first: what the dock's pass list shows. Its map is not kept: the record
## keeps the timings composed.

## How it was made ("drag", "scrub", "sketch", "move beat", "command line"...).
var technique: String = ""
## The paths of the tracks it timed, each once, in track order; empty when it
## timed every track.
var scope: PackedStringArray = PackedStringArray()
## The settings it was made with (plain data: names to numbers, strings,
## booleans).
var settings: Dictionary = {}
