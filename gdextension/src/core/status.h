// Plain result type of the core: no exceptions cross into the binding.
#pragma once

#include <string>

namespace dragimation {

// What went wrong, as a code the binding maps to a Godot Error and a sentence
// an animator can read.
enum class Code {
	ok = 0,
	invalid_argument,
	not_finite,
	unsorted,
	too_few,
	zero_length,
	not_monotonic,
	not_finalized,
	invalid_data, // a saved file's content
	no_path,      // a drag asked for before there is a path to drag along
	not_near,     // a press too far from the feature to start a drag
};

struct Status {
	Code code = Code::ok;
	std::string message;

	bool ok() const { return code == Code::ok; }
	static Status success() { return {}; }
	static Status fail(Code c, std::string m) { return {c, std::move(m)}; }
};

} // namespace dragimation
