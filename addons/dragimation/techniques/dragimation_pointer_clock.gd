class_name DragimationPointerClock
extends RefCounted
## What the performances acted with one pointer showed of its report period.
## An animator acts take after take with one mouse, whose report period does
## not change between them, while a stroke of a few editor frames pins it
## only loosely: each performance's events leave a range of periods whose
## report grids pass through all their frames' windows (event_timing.gd
## period_bounds, with events allowed to reach Godot as late as a loaded
## machine hands them over), and the period lies in every one of them. This
## keeps where they overlap, for the next performance to read its period
## within. A range that does not overlap it, or only far from the period its
## own events read, shows another pointer (a second mouse, a tablet): the
## memory starts again from that one.
##
## Whoever lives across performances holds one (the editor's techniques, the
## demo's stage view) and hands it to every performance (a drag and a scrub
## in one session use one mouse). Runtime-safe: no editor API.

## How far the period one performance's events alone read may lie from what
## earlier ones allow, as a part of it, for one pointer.
const SAME_POINTER: float = 0.03

var _slowest: float = NAN
var _fastest: float = NAN
# Which way what was carried pulled the last performance remembered from its
# own reading: -1 down to the memory's longest period, +1 up to its
# shortest, 0 not at all.
var _pulled: int = 0


## The periods (seconds) every performance remembered since the pointer last
## changed allows: [slowest, fastest]; empty when none is remembered.
func bounds() -> PackedFloat64Array:
	if is_nan(_slowest):
		return PackedFloat64Array()
	return PackedFloat64Array([_slowest, _fastest])


## The periods both carried (a bounds() as it was) and this performance's own
## (an event_timing.gd period_bounds) allow; empty when either is empty or
## they do not overlap (then the pointer changed, and only own says anything
## about it).
static func overlap(carried: PackedFloat64Array, own: PackedFloat64Array) -> PackedFloat64Array:
	if carried.size() != 2 or own.size() != 2:
		return PackedFloat64Array()
	var slowest: float = maxf(carried[0], own[0])
	var fastest: float = minf(carried[1], own[1])
	if not (slowest <= fastest):
		return PackedFloat64Array()
	return PackedFloat64Array([slowest, fastest])


## What a performance reads its period within: where carried and own (as in
## [method overlap]) overlap, provided that is near the period its events
## alone read (period, seconds: within SAME_POINTER of it; a stroke of a few
## loaded frames reads its own a few percent astray, not more). Empty
## otherwise: nothing carried, or another pointer, whose range can still
## overlap this one's where a stroke's frames pin its period only loosely.
static func within(
	carried: PackedFloat64Array, own: PackedFloat64Array, period: float
) -> PackedFloat64Array:
	var both: PackedFloat64Array = overlap(carried, own)
	if both.is_empty() or not is_finite(period):
		return PackedFloat64Array()
	var nearest: float = clampf(period, both[0], both[1])
	if absf(nearest - period) > SAME_POINTER * period:
		return PackedFloat64Array()
	return both


## Adds what one performance's events allow (own: [slowest, fastest]; empty:
## nothing, the memory stays as it is; period: the period its events alone
## read). Where that shows another pointer ([method within] is empty) the
## memory starts again from own. So it does where the memory pulled this
## performance's reading to one of its edges as it pulled the last one's:
## a misread stroke strays either way, a pointer a few percent off the one
## remembered (within SAME_POINTER of the memory's edge) strays the same
## way take after take, and would be read at that edge for good.
func remember(own: PackedFloat64Array, period: float) -> void:
	if own.size() != 2 or not (own[0] <= own[1]) or not is_finite(own[0] + own[1]):
		return
	var both: PackedFloat64Array = within(bounds(), own, period)
	var pulled: int = 0
	if both.size() == 2:
		pulled = int(signf(clampf(period, both[0], both[1]) - period))
	var kept: PackedFloat64Array = both
	if both.size() != 2 or (pulled != 0 and pulled == _pulled):
		kept = own
		pulled = 0
	_pulled = pulled
	_slowest = kept[0]
	_fastest = kept[1]


## Forgets every performance.
func forget() -> void:
	_slowest = NAN
	_fastest = NAN
	_pulled = 0
