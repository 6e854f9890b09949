extends "res://tests/runner/test_case.gd"
## The kept timing against its model: random clips and random sequences of
## every operation (tests/kept_timing/model/), the product's keys, handles,
## length and record compared with the model's after every step. A failure
## prints its seed and the shortest sequence found that reproduces it.
##
## DRAGIMATION_MODEL_SEED (default 2112), DRAGIMATION_MODEL_CLIPS (pairs of
## clips, default 200) and DRAGIMATION_MODEL_OPS (operations per pair,
## default 50) set the run; docs/TESTING.md says how to run a long one.

const ModelRun := preload("res://tests/kept_timing/model/model_run.gd")
const ModelSequences := preload("res://tests/kept_timing/model/model_sequences.gd")


func test_random_sequences_match_the_model() -> void:
	var seed: int = (
		int(OS.get_environment("DRAGIMATION_MODEL_SEED"))
		if OS.has_environment("DRAGIMATION_MODEL_SEED")
		else 2112
	)
	var clips: int = _setting("DRAGIMATION_MODEL_CLIPS", 200)
	var ops: int = _setting("DRAGIMATION_MODEL_OPS", 50)
	var steps: int = 0
	var refused: int = 0
	for i: int in clips:
		var rng: RandomNumberGenerator = RandomNumberGenerator.new()
		rng.seed = hash([seed, i])
		var sequence: Dictionary = ModelSequences.sequence(rng, ops)
		var run: ModelRun = ModelRun.new()
		run.run(sequence)
		steps += run.steps
		refused += run.refused
		if not run.failure.is_empty():
			var shortest: Dictionary = ModelSequences.shrink(sequence, run.failed_at)
			var again: ModelRun = ModelRun.new()
			again.trace = OS.has_environment("DRAGIMATION_MODEL_TRACE")
			again.run(shortest)
			print(
				(
					"model mismatch, seed %d, sequence %d: %s\nshortest (%d operations): %s\n%s"
					% [
						seed,
						i,
						run.failure,
						(shortest.ops as Array).size(),
						again.failure,
						ModelSequences.describe(shortest)
					]
				)
			)
			fail_test("seed %d sequence %d: %s" % [seed, i, again.failure])
			return
	print("model: %d operations over %d pairs of clips, %d refused alike" % [steps, clips, refused])
	assert_eq(steps, clips * ops, "every operation ran")
	assert_lt(refused, steps / 2, "most operations did something")


func _setting(name: String, fallback: int) -> int:
	return int(OS.get_environment(name)) if OS.has_environment(name) else fallback
