extends RefCounted
## What a kept timing holds (DragimationTiming is it, with what it does; the
## codec reads and writes it): the clip's authored length, every track as the
## timing knows it, the composed timings they play through, and the list of
## timings applied.

const TimedTrack := preload("res://addons/dragimation/kept_timing/timed_track.gd")
const PassRecord := preload("res://addons/dragimation/kept_timing/pass_record.gd")
## How far (s of playback, at any source time) a kept timing may be from the
## exact composition it stands for: maps are kept simplified within it.
const TOLERANCE: float = 1e-4

## The animation's length before the first timing.
var original_length: float = 0.0
## One entry per track, in the track order of the last write.
var tracks: Array[TimedTrack] = []
## The composed timings (original source time to playback time now) that
## the tracks play through (TimedTrack.timing), each finalized.
var timings: Array[DragimationTimeMap] = []
## Each applied timing, oldest first.
var passes: Array[PassRecord] = []
