// libFuzzer target: random curves, thresholds and salient point lists
// through salient_points() and match_sketch(). Any crash or sanitizer report
// is a bug; the invariants below are checked on every input.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/salient_points.h"
#include "core/sketch_match.h"

namespace {

struct Bytes {
	const uint8_t *data;
	size_t size;
	// A small signed number: curves wander, with repeats and reversals.
	double step() {
		if (size == 0) {
			return 0.0;
		}
		const double v = (static_cast<int>(*data) - 128) / 8.0;
		++data;
		--size;
		return v;
	}
	uint8_t byte() {
		if (size == 0) {
			return 0;
		}
		const uint8_t v = *data;
		++data;
		--size;
		return v;
	}
};

void check(bool ok, const char *what) {
	if (!ok) {
		std::fprintf(stderr, "invariant broken: %s\n", what);
		std::abort();
	}
}

dragimation::TimedCurve walk(Bytes *in, size_t n) {
	dragimation::TimedCurve c;
	double x = 0.0, y = 0.0, t = 0.0;
	for (size_t i = 0; i < n; ++i) {
		x += in->step();
		y += in->step();
		t += std::fabs(in->step()) / 16.0; // holds (dt = 0) included
		c.times.push_back(t);
		c.points.push_back({x, y, 0.0});
	}
	return c;
}

std::vector<size_t> picks(Bytes *in, size_t n) {
	std::vector<size_t> out;
	const size_t count = in->byte() % 6;
	for (size_t i = 0; i < count; ++i) {
		out.push_back(n == 0 ? 0 : in->byte() % n);
	}
	return out;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
	Bytes in{data, size};
	const size_t n_path = in.byte() % 200;
	const size_t n_stroke = in.byte() % 200;
	const double threshold = in.byte() / 8.0;
	const dragimation::TimedCurve path = walk(&in, n_path);
	const dragimation::TimedCurve stroke = walk(&in, n_stroke);

	std::vector<size_t> path_salient;
	std::vector<size_t> stroke_salient;
	check(dragimation::salient_points(path.points, threshold, &path_salient).ok(), "a threshold of 0 or more is valid");
	check(dragimation::salient_points(stroke.points, threshold, &stroke_salient).ok(), "a threshold of 0 or more is valid");
	for (size_t i = 0; i < path_salient.size(); ++i) {
		check(path_salient[i] > 0 && path_salient[i] + 1 < n_path, "salient point inside the curve");
		check(i == 0 || path_salient[i] > path_salient[i - 1], "salient points in order");
	}

	std::vector<double> playback;
	const dragimation::Status found = dragimation::match_sketch(path, path_salient, stroke, stroke_salient, &playback);
	if (found.ok()) {
		check(path_salient.size() == stroke_salient.size(), "a match needs equal counts");
		check(playback.size() == n_path, "one playback time per path point");
		for (size_t i = 0; i < playback.size(); ++i) {
			check(std::isfinite(playback[i]), "finite playback");
			check(i == 0 || playback[i] >= playback[i - 1], "playback never goes back");
			check(playback[i] >= stroke.times.front() && playback[i] <= stroke.times.back(), "inside the stroke's time");
		}
	} else {
		check(playback.empty(), "nothing written on failure");
	}

	// Hand-edited lists (any order, duplicates, ends): refused or matched, never a crash.
	std::vector<double> edited;
	const dragimation::Status manual = dragimation::match_sketch(path, picks(&in, n_path), stroke, picks(&in, n_stroke), &edited);
	check(manual.ok() || edited.empty(), "nothing written on a refused edit");
	return 0;
}
