// Benchmarks of the C++ core alone, run by `tools/dev bench`: the projector
// against its brute-force reference, and path smoothing at any sigma. Prints
// a table and writes the JSON given as the first argument. Compare the
// figures as ratios, not against fixed numbers.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/drag_projector.h"
#include "core/motion_path.h"

namespace {

using dragimation::DragProjector;
using dragimation::MotionPath;
using dragimation::Vec3;
using Clock = std::chrono::steady_clock;

constexpr int kDragEvents = 300;
constexpr double kEventAdvancePx = 3.0;
constexpr double kK = 0.5;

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

// Nanoseconds per drag event, best of three drags.
double drag_ns(const MotionPath &path, bool bruteforce) {
	std::vector<Vec3> cursors;
	const auto &pts = path.points();
	for (int e = 0; e < kDragEvents; ++e) {
		const std::size_t index = std::min(pts.size() - 1, static_cast<std::size_t>(std::lround((e + 1) * kEventAdvancePx)));
		cursors.push_back({pts[index].x + 0.8, pts[index].y - 0.6, 0.0});
	}
	double best = 1e300;
	double sink = 0.0;
	for (int repeat = 0; repeat < 3; ++repeat) {
		DragProjector projector;
		projector.set_path(&path);
		(void)projector.set_k(kK);
		if (!projector.begin(pts.front(), 24.0, 0.0).ok()) {
			std::fprintf(stderr, "core_bench: the drag did not start\n");
			return -1.0;
		}
		const Clock::time_point start = Clock::now();
		for (const Vec3 &c : cursors) {
			sink += bruteforce ? projector.move_bruteforce(c).time : projector.move(c).time;
		}
		best = std::min(best, seconds_since(start) * 1e9 / kDragEvents);
	}
	if (!(sink >= 0.0)) {
		std::fprintf(stderr, "core_bench: unexpected source times\n");
	}
	return best;
}

} // namespace

int main(int argc, char **argv) {
	const char *out_path = argc > 1 ? argv[1] : "build/bench/core_results.json";
	std::string json = "{\n  \"core_projection\": [\n";
	std::printf("core projection: ns per drag event (%d events, %.0f px apart)\n", kDragEvents, kEventAdvancePx);
	std::printf("%10s %14s %14s\n", "samples", "cpp", "cpp brute");
	const int sizes[] = {1000, 10000, 100000, 1000000};
	bool first = true;
	for (int n : sizes) {
		std::vector<double> times;
		std::vector<Vec3> points;
		wave(n, &times, &points);
		MotionPath path;
		if (!path.build(times, points, 1.0, 0.0).ok()) {
			std::fprintf(stderr, "core_bench: the path did not build\n");
			return 1;
		}
		const double fast = drag_ns(path, false);
		const double brute = drag_ns(path, true);
		std::printf("%10d %14.0f %14.0f\n", n, fast, brute);
		json += std::string(first ? "" : ",\n") + "    {\"samples\": " + std::to_string(n) +
		        ", \"cpp_ns_per_event\": " + std::to_string(fast) + ", \"cpp_bruteforce_ns_per_event\": " + std::to_string(brute) + "}";
		first = false;
	}
	json += "\n  ],\n  \"core_smoothing\": [\n";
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
