// The error convention of the bound classes: a call that can fail returns a
// Godot Error, and get_error_message() describes what went wrong in the last
// call (the binding clears it before every other call, so it is never an
// older call's message).
#pragma once

#include <cstdint>
#include <string>

#include "../binding/classdb.h"
#include "../core/status.h"

namespace dragimation {

// Godot's Error values (core/error/error_list.h) that the classes return.
enum GodotError : std::int64_t {
	kOk = 0,
	kFailed = 1,
	kErrUnconfigured = 3,
	kErrInvalidData = 30,
	kErrInvalidParameter = 31,
};

// ERR_INVALID_PARAMETER for bad arguments, ERR_INVALID_DATA for bad data,
// ERR_UNCONFIGURED when a step was skipped (retiming an unfinalized map,
// dragging without a path), FAILED for a press that starts no drag.
inline std::int64_t error_code(const Status &s) {
	switch (s.code) {
		case Code::ok:
			return kOk;
		case Code::invalid_argument:
			return kErrInvalidParameter;
		case Code::not_finalized:
		case Code::no_path:
			return kErrUnconfigured;
		case Code::not_near:
			return kFailed;
		default:
			return kErrInvalidData;
	}
}

struct Reporting : gdx::Instance {
	std::string error_message;

	std::string get_error_message() const { return error_message; }
	// Records s's message and returns its Error.
	std::int64_t report(const Status &s) {
		error_message = s.message;
		return error_code(s);
	}
};

} // namespace dragimation
