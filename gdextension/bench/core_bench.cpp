// Benchmarks of the C++ core alone, run by `tools/dev bench`: the projector
// against eq. 1's plain scan and a brute-force scan (tests/eq1_reference.h,
// not in the library), and path smoothing at any sigma. Prints a table and
// writes the JSON given as the first argument. The targets are ratios within
// this run, since absolute times vary with the machine and its load.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../tests/eq1_reference.h"
#include "core/drag_projector.h"
#include "core/motion_path.h"

namespace {

using dragimation::DragProjector;
using dragimation::MotionPath;
using dragimation::Vec3;
using dragimation::testing::Eq1Reference;
using Clock = std::chrono::steady_clock;

constexpr int kDragEvents = 300;
constexpr double kEventAdvancePx = 3.0;
constexpr double kK = 0.5;
// Each drag is timed this many times, the fastest kept: the others met the
// machine's other work.
constexpr int kRepeats = 30;

double seconds_since(Clock::time_point start) {
	return std::chrono::duration<double>(Clock::now() - start).count();
}

// A long wave at about 1 px per sample, like run_bench.gd's path.
void wave(int n, std::vector<double> *times, std::vector<Vec3> *points) {
	times->resize(static_cast<std::size_t>(n));
	points->resize(static_cast<std::size_t>(n));
	for (int i = 0; i < n; ++i) {
		(*times)[static_cast<std::size_t>(i)] = i / 240.0;
		(*points)[static_cast<std::size_t>(i)] = {i * 0.7, 300.0 + 120.0 * std::sin(i * 0.02), 0.0};
	}
}

// How a drag event is projected: eq. 1's plain scan, its full scan, the
// projector's live projection (what a drag pays per event), the same with
// the raw projection at every event, or the raw projection alone, asked for
// each event once the drag is over.
enum class Way { plain, brute, advance, move, raw_after };

std::vector<Vec3> drag_cursors(const MotionPath &path) {
	std::vector<Vec3> cursors;
	const auto &pts = path.points();
	for (int e = 0; e < kDragEvents; ++e) {
		const std::size_t index = std::min(pts.size() - 1, static_cast<std::size_t>(std::lround((e + 1) * kEventAdvancePx)));
		cursors.push_back({pts[index].x + 0.8, pts[index].y - 0.6, 0.0});
	}
	return cursors;
}

// One event of a drag, projected the given way.
template <Way way> double project(DragProjector *projector, Eq1Reference *reference, const MotionPath &path, Vec3 c, double arc) {
	if constexpr (way == Way::plain) {
		return reference->move(c, true);
	} else if constexpr (way == Way::brute) {
		return reference->move(c, false);
	} else if constexpr (way == Way::advance) {
		return projector->advance(c).time;
	} else if constexpr (way == Way::move) {
		return projector->move(c).raw_time;
	} else {
		return path.time_at(projector->raw_arc(c, arc));
	}
}

// Nanoseconds per drag event, best of kRepeats drags.
template <Way way> double drag_ns(const MotionPath &path) {
	const std::vector<Vec3> cursors = drag_cursors(path);
	double best = 1e300;
	double sink = 0.0;
	const int repeats = way == Way::brute ? 3 : kRepeats;
	for (int repeat = 0; repeat < repeats; ++repeat) {
		DragProjector projector;
		projector.set_path(&path);
		(void)projector.set_k(kK);
		Eq1Reference reference(&path, kK);
		reference.begin(0.0);
		if (!projector.begin(path.points().front(), 24.0, 0.0).ok()) {
			std::fprintf(stderr, "core_bench: the drag did not start\n");
			return -1.0;
		}
		std::vector<double> arcs(cursors.size(), 0.0);
		if (way == Way::raw_after) {
			for (std::size_t e = 0; e < cursors.size(); ++e) {
				arcs[e] = projector.advance(cursors[e]).arc;
			}
		}
		const Clock::time_point start = Clock::now();
		for (std::size_t e = 0; e < cursors.size(); ++e) {
			sink += project<way>(&projector, &reference, path, cursors[e], arcs[e]);
		}
		best = std::min(best, seconds_since(start) * 1e9 / kDragEvents);
	}
	if (!(sink >= 0.0)) {
		std::fprintf(stderr, "core_bench: unexpected source times\n");
	}
	return best;
}

const char *verdict(bool met) {
	return met ? "met" : "missed";
}

} // namespace

int main(int argc, char **argv) {
	const char *out_path = argc > 1 ? argv[1] : "build/bench/core_results.json";
	std::string json = "{\n  \"core_projection\": [\n";
	std::printf("core projection: ns per drag event (%d events, %.0f px apart; best of %d)\n", kDragEvents, kEventAdvancePx, kRepeats);
	std::printf("%10s %10s %10s %10s %10s %12s %12s\n", "samples", "plain", "projector", "+raw", "raw after", "brute", "proj/plain");
	const int sizes[] = {1000, 10000, 100000, 1000000};
	bool first = true;
	double advance_small = 0.0;
	double advance_large = 0.0;
	double worst_ratio = 0.0;
	for (int n : sizes) {
		std::vector<double> times;
		std::vector<Vec3> points;
		wave(n, &times, &points);
		MotionPath path;
		if (!path.build(times, points, 1.0, 0.0).ok()) {
			std::fprintf(stderr, "core_bench: the path did not build\n");
			return 1;
		}
		const double plain = drag_ns<Way::plain>(path);
		const double advance = drag_ns<Way::advance>(path);
		const double moved = drag_ns<Way::move>(path);
		const double raw_after = drag_ns<Way::raw_after>(path);
		// The full scan grows with the path (at 1e6 samples, minutes).
		const double brute = n <= 100000 ? drag_ns<Way::brute>(path) : -1.0;
		const double ratio = advance / plain;
		worst_ratio = std::max(worst_ratio, ratio);
		advance_small = n == sizes[0] ? advance : advance_small;
		advance_large = advance;
		std::printf("%10d %10.0f %10.0f %10.0f %10.0f %12.0f %12.2f\n", n, plain, advance, moved, raw_after, brute, ratio);
		char row[320];
		std::snprintf(row, sizeof(row),
		        "    {\"samples\": %d, \"plain_eq1_ns_per_event\": %.1f, \"cpp_ns_per_event\": %.1f, "
		        "\"cpp_with_raw_ns_per_event\": %.1f, \"raw_after_ns_per_event\": %.1f, \"cpp_bruteforce_ns_per_event\": %.1f}",
		        n, plain, advance, moved, raw_after, brute);
		json += std::string(first ? "" : ",\n") + row;
		first = false;
	}
	const double flat = advance_large / advance_small;
	std::printf(
	        "projector / plain eq. 1 scan, worst over the sizes: %.2fx (target <= 1.5x): %s\n", worst_ratio, verdict(worst_ratio <= 1.5));
	std::printf("projector per event, 1e6 samples / 1e3 samples: %.2fx (target <= 1.5x): %s\n", flat, verdict(flat <= 1.5));
	char ratios[200];
	std::snprintf(ratios, sizeof(ratios),
	        "\n  ],\n  \"core_projection_ratios\": {\"projector_over_plain_worst\": %.3f, \"projector_1e6_over_1e3\": %.3f}", worst_ratio,
	        flat);
	json += ratios;
	json += ",\n  \"core_smoothing\": [\n";
	// 114k input samples (a long clip) resampled at 1 px.
	std::printf("path smoothing: ms per build of a smoothed path (about 206k samples)\n");
	std::printf("%14s %10s\n", "sigma px", "ms");
	const double sigmas[] = {0.0, 8.0, 1e3, 1e9};
	first = true;
	for (double sigma : sigmas) {
		std::vector<double> times;
		std::vector<Vec3> points;
		wave(80000 * 10 / 7, &times, &points);
		MotionPath path;
		const Clock::time_point start = Clock::now();
		if (!path.build(times, points, 1.0, sigma).ok()) {
			std::fprintf(stderr, "core_bench: the smoothed path did not build\n");
			return 1;
		}
		const double ms = seconds_since(start) * 1e3;
		std::printf("%14g %10.1f   (%zu samples)\n", sigma, ms, path.size());
		char row[160];
		std::snprintf(row, sizeof(row), "    {\"sigma_px\": %g, \"samples\": %zu, \"ms\": %.3f}", sigma, path.size(), ms);
		json += std::string(first ? "" : ",\n") + row;
		first = false;
	}
	json += "\n  ]\n}\n";
	std::FILE *f = std::fopen(out_path, "w");
	if (f == nullptr || std::fputs(json.c_str(), f) < 0 || std::fclose(f) != 0) {
		std::fprintf(stderr, "core_bench: could not write %s\n", out_path);
		return 1;
	}
	std::printf("wrote %s\n", out_path);
	return 0;
}
