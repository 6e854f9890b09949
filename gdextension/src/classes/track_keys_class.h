// DragimationTrackKeys: an Animation track's key times read, compared and
// rewritten in one call per track, where GDScript makes one engine call per
// key (what retiming a long clip spends its time on).
#pragma once

#include <cstdint>
#include <vector>

#include "reporting.h"

namespace dragimation {

struct TrackKeysClass : Reporting {
	std::vector<double> get_times(const gdx::Object &animation, std::int64_t track);
	std::int64_t first_close_key(const std::vector<double> &times);
	std::int64_t first_moved_key(const gdx::Object &animation, std::int64_t track, const std::vector<double> &times);
	std::int64_t rebuild(const gdx::Object &animation, std::int64_t track, const std::vector<double> &times, const gdx::Array &values);

	static void bind(gdx::ClassBinder<TrackKeysClass> &b);

private:
	// The track's key count, or -1 with a message when animation is no
	// Animation or has no such track.
	std::int64_t key_count(const gdx::Object &animation, std::int64_t track);
};

} // namespace dragimation
