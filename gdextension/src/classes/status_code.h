// Maps core statuses to Godot Error values.
#pragma once

#include <cstdint>

#include "../core/status.h"

namespace dragimation {

// OK, ERR_INVALID_PARAMETER for bad arguments, ERR_INVALID_DATA for bad data,
// ERR_UNCONFIGURED when a step was skipped (retiming an unfinalized map).
inline std::int64_t error_code(const Status &s) {
	switch (s.code) {
		case Code::ok:
			return 0;
		case Code::invalid_argument:
		case Code::too_far:
			return 31;
		case Code::not_finalized:
			return 3;
		default:
			return 30;
	}
}

} // namespace dragimation
