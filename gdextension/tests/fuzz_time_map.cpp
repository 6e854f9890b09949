// libFuzzer target: random tuples, maps and cursors through the time map,
// the retimer and the projector. Any crash or sanitizer report is a bug; the
// invariants below are checked on every input.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "core/drag_projector.h"
#include "core/key_retimer.h"
#include "core/map_compose.h"
#include "core/map_simplify.h"
#include "core/motion_path.h"
#include "core/time_map.h"

namespace {

struct Reader {
	const uint8_t *data;
	size_t size;
	double next() {
		double v = 0.0;
		if (size >= sizeof(double)) {
			std::memcpy(&v, data, sizeof(double));
			data += sizeof(double);
			size -= sizeof(double);
		} else if (size > 0) {
			v = static_cast<double>(*data) / 16.0;
			++data;
			--size;
		}
		return v;
	}
};

// A count in [0, limit) from any double, NaN and infinities included.
int count(double v, int limit) {
	if (!std::isfinite(v)) {
		return 0;
	}
	return static_cast<int>(std::fmod(std::fabs(v), static_cast<double>(limit)));
}

void check_at(bool ok, const char *what, int line) {
	if (!ok) {
		std::fprintf(stderr, "invariant failed at line %d: %s\n", line, what);
		std::abort();
	}
}

#define check(cond) check_at((cond), #cond, __LINE__)

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) {
	using namespace dragimation;
	Reader r{data, size};
	TimeMap map;
	const int tuples = count(r.next(), 32);
	for (int i = 0; i < tuples; ++i) {
		(void)map.add(r.next(), r.next());
	}
	for (std::size_t i = 1; i < map.size(); ++i) {
		check(map.source()[i] >= map.source()[i - 1]);
		check(map.playback()[i] > map.playback()[i - 1]);
	}
	// Lookups take any double, NaN and infinities included (NaN read out of
	// bounds here once).
	for (int i = 0; i < 4; ++i) {
		const double q = r.next();
		const double s = map.source_at(q);
		const double p = map.playback_at(q);
		check(!std::isnan(q) || (std::isnan(s) && std::isnan(p)));
		(void)map.rate_at(q);
	}
	if (map.finalize(r.next(), r.next(), r.next()).ok()) {
		// The kept timing's simplification stays within its tolerance (where
		// times are small enough for a double to resolve it) and a map
		// composes with itself or is refused, never crashes.
		double largest = 0.0;
		for (std::size_t i = 0; i < map.size(); ++i) {
			largest = std::max({largest, std::fabs(map.source()[i]), std::fabs(map.playback()[i])});
		}
		TimeMap simple;
		if (simplify_map(map, 1e-4, 1e-5, &simple).ok() && largest < 1e6) {
			for (double s : map.source()) {
				check(std::fabs(simple.playback_at(s) - map.playback_at(s)) <= 1e-4);
			}
			check(simple.size() <= map.size());
		}
		TimeMap twice;
		if (compose_maps(map, map, &twice).ok()) {
			for (std::size_t i = 1; i < twice.size(); ++i) {
				check(twice.playback()[i] > twice.playback()[i - 1]);
			}
		}
		std::vector<double> keys;
		double t = r.next();
		for (int i = 0; i < 8 && std::isfinite(t); ++i) {
			keys.push_back(t);
			t += std::fabs(r.next()) + 1e-3;
		}
		std::vector<double> out;
		RetimeOptions options;
		options.relative_separation = count(r.next(), 3) * 1e-5;
		if (retime_keys(map, keys, options, &out).ok()) {
			check(out.size() == keys.size());
			for (std::size_t i = 0; i < out.size(); ++i) {
				const double mapped = map.playback_at(keys[i]);
				check(out[i] >= mapped); // a push only goes forward
				if (i > 0) {
					check(out[i] > out[i - 1]);
					// Pushed only on a real collision, and then to exactly the gap.
					const double gap = std::max(std::min(options.min_separation, keys[i] - keys[i - 1]),
					        options.relative_separation * std::max(std::fabs(out[i - 1]), std::fabs(mapped)));
					check(out[i] == mapped || out[i] == out[i - 1] + gap);
					check(out[i] == mapped || mapped - out[i - 1] < gap);
				} else {
					check(out[i] == mapped);
				}
			}
		}
	}

	std::vector<double> times;
	std::vector<Vec3> points;
	const int n = count(r.next(), 64);
	for (int i = 0; i < n; ++i) {
		times.push_back(r.next());
		points.push_back({r.next(), r.next(), 0.0});
	}
	MotionPath path;
	const double spacing = std::fabs(r.next());
	// Paths of millions of samples are the benchmark's business: they only
	// slow the search down here.
	double reach = 0.0;
	for (std::size_t i = 1; i < points.size(); ++i) {
		reach += length(points[i] - points[i - 1]);
	}
	const bool small = std::isfinite(reach) && spacing > 1e-3 && reach / spacing < 200000.0;
	if (small && path.build(times, points, spacing, static_cast<double>(count(r.next(), 10))).ok()) {
		DragProjector projector;
		projector.set_path(&path);
		check(projector.set_k(count(r.next(), 4) * 0.5).ok());
		check(!projector.set_k(r.next() * 1e306).ok() || projector.k() <= DragProjector::kMaxK);
		const double t = r.next();
		const double arc = path.arc_at_time(t);
		check(std::isnan(t) == std::isnan(arc));
		check(std::isnan(arc) || (arc >= 0.0 && arc <= path.length()));
		check(!projector.begin(path.point_at(0.0), r.next() * std::nan(""), 0.0).ok());
		const Vec3 start = path.point_at(0.0);
		if (projector.begin(start, 1.0, 0.0).ok()) {
			double previous = 0.0;
			for (int i = 0; i < 16; ++i) {
				const Projection p = projector.move({r.next(), r.next(), 0.0});
				check(p.arc >= previous);
				check(p.arc <= path.length() + 1e-9);
				previous = p.arc;
			}
		}
	}
	return 0;
}
