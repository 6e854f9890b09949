// Prints a digest of the core's outputs on fixed inputs, one line per case:
// "<case> <values> <FNV-1a 64 of the doubles' bit patterns>". The same
// program built for each platform must print the same lines: that is how
// results are compared bit for bit across instruction sets and C libraries
// (tests/platforms/compare_digests.py). Identity cases also print the
// digest of their input, which their output must equal.
//
// Inputs are made from integers with + - * / and sqrt only (each correctly
// rounded by IEEE 754 everywhere), never from a C library's sin or exp, nor
// from a <random> distribution (whose algorithm each standard library
// chooses), so every platform starts from the same bits.
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/drag_projector.h"
#include "core/key_retimer.h"
#include "core/motion_path.h"
#include "core/path_fit.h"
#include "core/path_fit_trend.h"
#include "core/salient_points.h"
#include "core/sketch_match.h"
#include "core/time_map.h"

namespace dragimation {
namespace {

int failures = 0;

class Digest {
public:
	void add(double v) {
		std::uint64_t bits;
		std::memcpy(&bits, &v, sizeof bits);
		for (int i = 0; i < 8; ++i) {
			hash_ = (hash_ ^ ((bits >> (8 * i)) & 0xffu)) * 0x100000001b3ull;
		}
		++count_;
	}
	void add(const std::vector<double> &vs) {
		for (double v : vs) {
			add(v);
		}
	}
	void add(Vec3 p) {
		add(p.x);
		add(p.y);
		add(p.z);
	}
	void print(const std::string &name) const { std::printf("%s %zu %016" PRIx64 "\n", name.c_str(), count_, hash_); }

private:
	std::uint64_t hash_ = 0xcbf29ce484222325ull;
	std::size_t count_ = 0;
};

void check(const Status &s, const char *what) {
	if (!s.ok()) {
		std::printf("FAILED %s: %s\n", what, s.message.c_str());
		++failures;
	}
}

// A double in [0, 1) from 53 raw bits of a generator whose output the
// standard fixes.
double unit(std::mt19937_64 &rng) {
	return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
}

std::vector<double> clip(std::size_t keys, double rate, double offset) {
	std::vector<double> out(keys);
	for (std::size_t i = 0; i < keys; ++i) {
		out[i] = static_cast<double>(i) / rate + offset;
	}
	return out;
}

// Godot's separations where its keys can be held that far apart (as in
// key_retimer_identity_test.cpp), the core's defaults elsewhere.
void identity_case(const std::string &name, const std::vector<double> &keys, double rate, double length, bool from_file) {
	TimeMap map;
	if (from_file) {
		check(map.assign_finalized({0.0, length}, {0.0, length}), "assign_finalized");
	} else {
		check(map.add(0.0, 0.0), "add");
		check(map.add(length, length), "add");
		check(map.finalize(0.0, length, 1.0), "finalize");
	}
	RetimeOptions options;
	if (1.0 / rate > 1.05e-5 * length) {
		options.min_separation = 1e-4;
		options.relative_separation = 1.05e-5;
	}
	std::vector<double> out;
	check(retime_keys(map, keys, options, &out), "retime_keys");
	Digest in;
	in.add(keys);
	in.print("identity." + name + ".in");
	Digest got;
	got.add(out);
	got.print("identity." + name + ".out");
}

void identities() {
	identity_case("ten_minutes_120hz", clip(72001, 120.0, 0.0), 120.0, 600.0, false);
	identity_case("one_million_keys_1ms", clip(1000001, 1000.0, 0.0), 1000.0, 1000.0, false);
	std::mt19937_64 rng(20121);
	const double rates[] = {24.0, 30.0, 60.0, 120.0, 240.0};
	for (int trial = 0; trial < 8; ++trial) {
		const double seconds = 1.0 + unit(rng) * 899.0;
		const double rate = rates[trial % 5];
		const double offset = unit(rng) * 0.01;
		const std::vector<double> keys = clip(static_cast<std::size_t>(seconds * rate) + 1, rate, offset);
		const double length = keys.back() + unit(rng);
		identity_case("random_" + std::to_string(trial), keys, rate, length, trial % 2 == 0);
	}
}

// A performance of a ten-second clip acted at a varying pace.
TimeMap acted_map(std::mt19937_64 &rng) {
	TimeMap map;
	double playback = 0.0;
	for (int i = 0; i <= 600; ++i) {
		check(map.add(10.0 * i / 600.0, playback), "add");
		playback += (0.2 + 3.0 * unit(rng)) / 60.0;
	}
	check(map.finalize(0.0, 10.0, 1.0), "finalize");
	return map;
}

void time_maps() {
	std::mt19937_64 rng(7);
	const TimeMap map = acted_map(rng);
	Digest tuples;
	tuples.add(map.source());
	tuples.add(map.playback());
	tuples.print("time_map.finalized");
	Digest samples;
	for (int i = 0; i <= 1000; ++i) {
		samples.add(map.playback_at(i / 100.0));
		samples.add(map.source_at(map.playback().back() * i / 1000.0));
		samples.add(map.rate_at(i / 100.0));
	}
	samples.print("time_map.lookups");
	std::vector<double> out;
	check(retime_keys(map, clip(241, 24.0, 0.0), RetimeOptions{}, &out), "retime_keys");
	Digest keys;
	keys.add(out);
	keys.print("retime.acted_24fps");
}

// A bouncing ball seen from the side, from polynomials only.
void bounces(std::vector<double> *times, std::vector<Vec3> *points) {
	for (int b = 0; b < 4; ++b) {
		for (int i = (b == 0 ? 0 : 1); i <= 80; ++i) {
			const double u = i / 80.0;
			times->push_back(b + u);
			points->push_back({(b + u) * 200.0, 300.0 - 600.0 * u * (1.0 - u), 0.0});
		}
	}
}

void drags() {
	std::vector<double> times;
	std::vector<Vec3> points;
	bounces(&times, &points);
	MotionPath path;
	check(path.build(times, points, 1.0, 0.0), "build");
	Digest arcs;
	arcs.add(path.arcs());
	arcs.add(path.times());
	arcs.print("motion_path.bounces");
	// A hand that follows the path with up to 2 px of jitter.
	std::mt19937_64 rng(11);
	std::vector<Vec3> cursors;
	std::vector<double> event_times;
	for (int e = 0; e <= 600; ++e) {
		const Vec3 on = path.point_at(path.length() * e / 600.0);
		cursors.push_back({on.x + 4.0 * unit(rng) - 2.0, on.y + 4.0 * unit(rng) - 2.0, 0.0});
		event_times.push_back(e / 120.0);
	}
	DragProjector projector;
	projector.set_path(&path);
	check(projector.begin(cursors[0], 24.0, 0.0), "begin");
	std::vector<double> live{projector.active_arc()};
	Digest moves;
	for (std::size_t i = 1; i < cursors.size(); ++i) {
		const Projection p = projector.move(cursors[i]);
		live.push_back(p.arc);
		moves.add(p.arc);
		moves.add(p.time);
		moves.add(p.raw_arc);
		moves.add(static_cast<double>(p.segment));
	}
	moves.print("drag.projections");
	const std::vector<double> fitted = fit_arcs(path, cursors, live, 96.0);
	Digest fit;
	fit.add(fitted);
	fit.print("drag.fit_arcs");
	Digest trend;
	trend.add(jitter_variance(cursors));
	trend.add(trend_times(path, event_times, fitted, 2.0, jitter_variance(cursors)));
	trend.print("drag.trend_times");
}

void sketches() {
	std::vector<double> times;
	std::vector<Vec3> points;
	bounces(&times, &points);
	// The stroke copies the path at half the size, drawn faster at first.
	TimedCurve stroke;
	for (std::size_t i = 0; i < points.size(); ++i) {
		const double t = times[i];
		stroke.times.push_back(t * t / 4.0 + 0.5 * t);
		stroke.points.push_back({points[i].x * 0.5 + 40.0, points[i].y * 0.5 + 20.0, 0.0});
	}
	std::vector<std::size_t> path_salient;
	std::vector<std::size_t> stroke_salient;
	check(salient_points(points, 10.0, &path_salient), "salient_points");
	check(salient_points(stroke.points, 5.0, &stroke_salient), "salient_points");
	Digest salient;
	for (std::size_t i : path_salient) {
		salient.add(static_cast<double>(i));
	}
	for (std::size_t i : stroke_salient) {
		salient.add(static_cast<double>(i));
	}
	salient.add(arc_lengths_2d(points));
	salient.print("sketch.salient_points");
	std::vector<double> playback;
	check(match_sketch({times, points}, path_salient, stroke, stroke_salient, &playback), "match_sketch");
	Digest matched;
	matched.add(playback);
	matched.print("sketch.match");
}

} // namespace
} // namespace dragimation

int main() {
	dragimation::identities();
	dragimation::time_maps();
	dragimation::drags();
	dragimation::sketches();
	return dragimation::failures == 0 ? 0 : 1;
}
