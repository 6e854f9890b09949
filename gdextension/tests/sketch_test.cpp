#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/salient_points.h"
#include "core/sketch_match.h"
#include "test_paths.h"

namespace dragimation {
namespace {

using testing::bounces;
using testing::Samples;

// The salient points of a threshold the tests know is valid.
std::vector<std::size_t> salient(const std::vector<Vec3> &points, double threshold) {
	std::vector<std::size_t> found;
	EXPECT_TRUE(salient_points(points, threshold, &found).ok());
	return found;
}

TimedCurve curve_of(const Samples &s) {
	return {s.times, s.points};
}

// The stroke an animator draws copying the path: scaled, offset, and timed
// so that path time t is reached at pen time warp(t).
template <class Warp> TimedCurve copy_stroke(const Samples &path, double scale, Vec3 offset, Warp warp, double rate) {
	TimedCurve stroke;
	const double t0 = path.times.front();
	const double t1 = path.times.back();
	const double pen_end = warp(t1);
	std::size_t j = 0;
	for (double pen = warp(t0); pen <= pen_end + 1e-12; pen += 1.0 / rate) {
		// Invert the warp by bisection: the source time shown at this pen time.
		double lo = t0;
		double hi = t1;
		for (int it = 0; it < 60; ++it) {
			const double mid = 0.5 * (lo + hi);
			(warp(mid) < pen ? lo : hi) = mid;
		}
		const double t = 0.5 * (lo + hi);
		while (j + 2 < path.times.size() && path.times[j + 1] < t) {
			++j;
		}
		const double span = path.times[j + 1] - path.times[j];
		const double u = span > 0.0 ? std::clamp((t - path.times[j]) / span, 0.0, 1.0) : 0.0;
		stroke.times.push_back(pen);
		stroke.points.push_back(lerp(path.points[j], path.points[j + 1], u) * scale + offset);
	}
	return stroke;
}

TEST(SalientPoints, BouncingBallCuspsAndApexes) {
	// Three bounces: apexes (y minima on screen) and two floor cusps between.
	const Samples s = bounces(3, 3.0, 60);
	const auto found = salient(s.points, 10.0);
	ASSERT_EQ(found.size(), 5u);
	EXPECT_NEAR(s.times[found[0]], 0.5, 1e-9);
	EXPECT_NEAR(s.times[found[1]], 1.0, 1e-9);
	EXPECT_NEAR(s.times[found[2]], 1.5, 1e-9);
	EXPECT_NEAR(s.times[found[3]], 2.0, 1e-9);
	EXPECT_NEAR(s.times[found[4]], 2.5, 1e-9);
}

TEST(SalientPoints, ThresholdFiltersSmallWiggles) {
	// A straight line with a 3 px bump: salient at 2 px, gone at 5 px.
	std::vector<Vec3> pts;
	for (int i = 0; i <= 100; ++i) {
		const double bump = (i > 40 && i < 60) ? 3.0 * std::sin((i - 40) * M_PI / 20.0) : 0.0;
		pts.push_back({i * 2.0, 50.0 - bump, 0.0});
	}
	EXPECT_EQ(salient(pts, 2.0).size(), 1u);
	EXPECT_TRUE(salient(pts, 5.0).empty());
}

TEST(SalientPoints, PlateauGivesItsMiddle) {
	std::vector<Vec3> pts;
	for (int i = 0; i <= 30; ++i) {
		const double y = i < 10 ? i * 10.0 : (i <= 20 ? 100.0 : 100.0 - (i - 20) * 10.0);
		pts.push_back({0.0, y, 0.0});
	}
	const auto found = salient(pts, 5.0);
	ASSERT_EQ(found.size(), 1u);
	EXPECT_EQ(found[0], 15u);
}

TEST(SalientPoints, CornerOfBothAxesIsOnePoint) {
	// A circle traced once: four extrema (x max, y max, x min, y min) apart,
	// but a sharp V whose x and y turn together gives one point.
	std::vector<Vec3> v;
	for (int i = 0; i <= 40; ++i) {
		const double u = i / 40.0;
		v.push_back(u <= 0.5 ? Vec3{u * 200.0, u * 200.0, 0.0} : Vec3{200.0 - u * 200.0 + 0.0 * u, 200.0 - u * 200.0, 0.0});
	}
	EXPECT_EQ(salient(v, 10.0).size(), 1u);
	std::vector<Vec3> circle;
	for (int i = 0; i <= 400; ++i) {
		const double a = i * 2.0 * M_PI / 400.0 * 0.99;
		circle.push_back({100.0 * std::cos(a), 100.0 * std::sin(a), 0.0});
	}
	EXPECT_EQ(salient(circle, 10.0).size(), 3u);
}

// "At least threshold away on both sides": a bump of exactly the threshold
// counts, one a hair lower does not.
TEST(SalientPoints, ABumpOfExactlyTheThresholdCounts) {
	EXPECT_EQ(salient({{0, 0, 0}, {1, 10, 0}, {2, 0, 0}}, 10.0), std::vector<std::size_t>{1});
	EXPECT_TRUE(salient({{0, 0, 0}, {1, 9.999, 0}, {2, 0, 0}}, 10.0).empty());
}

// A threshold of 0 still ignores float noise, but not a real turn however small.
TEST(SalientPoints, AZeroThresholdIgnoresFloatNoise) {
	std::vector<Vec3> line;
	for (int i = 0; i <= 40; ++i) {
		line.push_back({static_cast<double>(i), 50.0 + (i % 2 == 0 ? 1e-12 : -1e-12), 0.0});
	}
	EXPECT_TRUE(salient(line, 0.0).empty());
	line[20].y += 1e-6;
	EXPECT_EQ(salient(line, 0.0), std::vector<std::size_t>{20});
}

// A y extremum at point 2 and an x extremum at point 4, 2.2 px apart along the
// curve: one corner, at the point between them.
TEST(SalientPoints, ExtremaCloserThanTheThresholdMergeMidway) {
	const std::vector<Vec3> corner{{0, 0, 0}, {50, 50, 0}, {52, 52, 0}, {53, 51.5, 0}, {54, 51, 0}, {0, 0, 0}};
	EXPECT_EQ(salient(corner, 10.0), std::vector<std::size_t>{3});
	EXPECT_EQ(salient(corner, 2.0), (std::vector<std::size_t>{2, 4})) << "apart at a smaller threshold";
}

TEST(SalientPoints, DegenerateInputGivesNone) {
	EXPECT_TRUE(salient({}, 5.0).empty());
	EXPECT_TRUE(salient({{0, 0, 0}, {1, 1, 0}}, 5.0).empty());
}

TEST(SalientPoints, AThresholdThatIsNotALengthIsRefused) {
	const std::vector<Vec3> v{{0, 0, 0}, {10, 10, 0}, {20, 0, 0}};
	for (double threshold : {std::nan(""), -1.0, -HUGE_VAL, HUGE_VAL}) {
		std::vector<std::size_t> out{7};
		const Status refused = salient_points(v, threshold, &out);
		EXPECT_EQ(refused.code, Code::invalid_argument) << threshold;
		EXPECT_EQ(refused.message, "the salient point threshold must be a finite number, 0 or more");
		EXPECT_EQ(out, std::vector<std::size_t>{7}) << "nothing written on refusal";
	}
	std::vector<std::size_t> out{7};
	EXPECT_TRUE(salient_points(v, 0.0, &out).ok()) << "0 is a threshold";
	EXPECT_EQ(out, std::vector<std::size_t>{1});
}

TEST(SketchMatch, NegativeSalientIndicesAreRefused) {
	std::vector<std::size_t> out{7};
	const Status refused = salient_indices({3, -1, 5}, &out);
	EXPECT_EQ(refused.code, Code::invalid_argument);
	EXPECT_EQ(refused.message, "a salient point index is negative");
	EXPECT_EQ(out, std::vector<std::size_t>{7}) << "nothing written on refusal";
	ASSERT_TRUE(salient_indices({0, 3, 4, 2147483647}, &out).ok()) << "0 is an index (match_sketch says it is an end)";
	EXPECT_EQ(out, (std::vector<std::size_t>{0, 3, 4, 2147483647u}));
}

TEST(SketchMatch, CopiedShapeReproducesThePace) {
	const Samples path = bounces(3, 3.0, 120);
	// The animator wants an ease-in: pen time = t^2 / 3 (slow start, fast end).
	auto warp = [](double t) { return t * t / 3.0 + 0.2 * t; };
	const TimedCurve stroke = copy_stroke(path, 0.5, {40.0, 20.0, 0.0}, warp, 240.0);
	const auto path_salient = salient(path.points, 10.0);
	const auto stroke_salient = salient(stroke.points, 10.0);
	ASSERT_EQ(path_salient.size(), stroke_salient.size());
	std::vector<double> playback;
	ASSERT_TRUE(match_sketch(curve_of(path), path_salient, stroke, stroke_salient, &playback).ok());
	ASSERT_EQ(playback.size(), path.times.size());
	double worst = 0.0;
	for (std::size_t i = 0; i < playback.size(); ++i) {
		worst = std::max(worst, std::abs(playback[i] - warp(path.times[i])));
	}
	EXPECT_LT(worst, 1.0 / 240.0) << "within one pen sample";
	for (std::size_t i = 1; i < playback.size(); ++i) {
		ASSERT_GE(playback[i], playback[i - 1]) << i;
	}
}

TEST(SketchMatch, ExtraWiggleIsACountMismatchUntilRemoved) {
	const Samples path = bounces(2, 2.0, 120);
	auto warp = [](double t) { return 1.5 * t; };
	TimedCurve stroke = copy_stroke(path, 1.0, {0.0, 0.0, 0.0}, warp, 240.0);
	// A quick wiggle on the first rise: 20 px further up and back.
	const std::size_t n = stroke.points.size();
	const std::size_t w0 = n / 10;
	const std::size_t w1 = w0 + 10;
	for (std::size_t i = w0; i < w1; ++i) {
		stroke.points[i].y -= 20.0 * std::sin(static_cast<double>(i - w0) * M_PI / 10.0);
	}
	const auto path_salient = salient(path.points, 10.0);
	auto stroke_salient = salient(stroke.points, 10.0);
	ASSERT_EQ(stroke_salient.size(), path_salient.size() + 2);
	std::vector<double> playback{42.0};
	const Status mismatch = match_sketch(curve_of(path), path_salient, stroke, stroke_salient, &playback);
	EXPECT_FALSE(mismatch.ok());
	EXPECT_NE(mismatch.message.find("3 salient points and the stroke has 5"), std::string::npos) << mismatch.message;
	EXPECT_EQ(playback, std::vector<double>{42.0}) << "nothing written on failure";
	// The wiggle's two extrema lie inside the first descent.
	std::vector<std::size_t> fixed;
	for (std::size_t idx : stroke_salient) {
		if (idx < w0 || idx > w1) {
			fixed.push_back(idx);
		}
	}
	ASSERT_EQ(fixed.size(), path_salient.size());
	ASSERT_TRUE(match_sketch(curve_of(path), path_salient, stroke, fixed, &playback).ok());
	// Outside the wiggled segment, the pace is exact.
	const double wiggle_end = stroke.times[fixed[0]];
	for (std::size_t i = 0; i < playback.size(); ++i) {
		if (playback[i] >= wiggle_end) {
			EXPECT_NEAR(playback[i], warp(path.times[i]), 1.0 / 240.0) << i;
		}
	}
}

TEST(SketchMatch, RejectsBadSalientPoints) {
	const Samples path = bounces(2, 2.0, 40);
	const TimedCurve stroke = copy_stroke(
	        path, 1.0, {}, [](double t) { return t; }, 60.0);
	std::vector<double> out;
	EXPECT_EQ(match_sketch(curve_of(path), {0}, stroke, {5}, &out).code, Code::invalid_argument);
	EXPECT_EQ(match_sketch(curve_of(path), {10, 5}, stroke, {5, 10}, &out).code, Code::unsorted);
	EXPECT_EQ(match_sketch(curve_of(path), {10}, stroke, {stroke.points.size() - 1}, &out).code, Code::invalid_argument);
	TimedCurve back = stroke;
	back.times[3] = -1.0;
	EXPECT_EQ(match_sketch(curve_of(path), {}, back, {}, &out).code, Code::unsorted);
	TimedCurve second_back = stroke;
	second_back.times[1] = second_back.times[0] - 0.01;
	EXPECT_EQ(match_sketch(curve_of(path), {}, second_back, {}, &out).code, Code::unsorted) << "the second time is checked too";
	TimedCurve nan = stroke;
	nan.points[2].x = std::nan("");
	EXPECT_EQ(match_sketch(curve_of(path), {}, nan, {}, &out).code, Code::not_finite);
	EXPECT_TRUE(out.empty());
}

TEST(SketchMatch, StillSegmentSpreadsByTime) {
	// The feature holds still for the second half: only time can place it.
	TimedCurve path;
	for (int i = 0; i <= 20; ++i) {
		path.times.push_back(i * 0.1);
		path.points.push_back({i <= 10 ? i * 10.0 : 100.0, 0.0, 0.0});
	}
	TimedCurve stroke;
	for (int i = 0; i <= 10; ++i) {
		stroke.times.push_back(i * 0.2);
		stroke.points.push_back({i * 5.0, 0.0, 0.0});
	}
	std::vector<double> out;
	ASSERT_TRUE(match_sketch(path, {}, stroke, {}, &out).ok());
	EXPECT_NEAR(out[5], 1.0, 1e-12);
	EXPECT_NEAR(out[10], 2.0, 1e-12);
	EXPECT_NEAR(out[20], 2.0, 1e-12) << "a stroke that ended gives the hold no time of its own";
}

} // namespace
} // namespace dragimation
