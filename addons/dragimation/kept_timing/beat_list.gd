extends RefCounted
## The beats of a kept timing over a scope (BeatEdits.beats): each a playback
## time (from 0 on) at which a key the clip was authored with sits now, on a
## track in scope, in order and each once, with the source (authored) time it stands
## for; and the timing the graph draws behind them.

## The beats' playback times, increasing.
var playback: PackedFloat64Array = PackedFloat64Array()
## The authored time of each (the earliest, where keys authored at different
## times sit on one beat).
var source: PackedFloat64Array = PackedFloat64Array()
## The timing most of the scope's tracks play through (DragimationTiming
## map_for).
var map: DragimationTimeMap


## How many beats there are.
func size() -> int:
	return playback.size()
