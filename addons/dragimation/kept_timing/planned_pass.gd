extends RefCounted
## A planned change of a kept timing (TimingPass): the retime, the keys a
## timing adds after it or a reset removes before it, the clip's record
## before and after, what to tell the user, and whether anything moves.
## TimingPass.apply carries it out, TimingPass.revert takes it back exactly.

const KeyCopy := preload("res://addons/dragimation/retime/key_copy.gd")

## The retime (DragimationRetimer.apply / revert).
var plan: DragimationRetimePlan
## Keys inserted after the retime (in-betweens, held poses).
var added: Array[KeyCopy] = []
## Keys removed before the retime (a reset's in-betweens and held poses).
var removed: Array[KeyCopy] = []
## The record's metadata value before and after (null: none).
var before: Variant = null
var after: Variant = null
## What the caller should tell the user although it went through, or "".
var note: String = ""
## False when no key, handle or length changes: then nothing is recorded and
## nothing need be written.
var moves: bool = false
