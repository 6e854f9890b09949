#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "core/motion_path.h"
#include "test_paths.h"

namespace dragimation {
namespace {

TEST(MotionPath, ResamplesAtRegularArcLength) {
	const auto s = testing::line(100.0, 2.0, 7);
	MotionPath path;
	ASSERT_TRUE(path.build(s.times, s.points, 1.0, 0.0).ok());
	EXPECT_EQ(path.size(), 101u);
	EXPECT_DOUBLE_EQ(path.length(), 100.0);
	for (std::size_t i = 1; i < path.size(); ++i) {
		EXPECT_NEAR(path.arcs()[i] - path.arcs()[i - 1], 1.0, 1e-9);
	}
	EXPECT_NEAR(path.time_at(50.0), 1.0, 1e-12);
	EXPECT_NEAR(path.point_at(25.0).x, 25.0, 1e-12);
}

// Bit for bit: the fit's rounded copy must lie on the same samples.
void expect_same_bits(const std::vector<Vec3> &a, const std::vector<Vec3> &b) {
	ASSERT_EQ(a.size(), b.size());
	for (std::size_t i = 0; i < a.size(); ++i) {
		ASSERT_EQ(std::memcmp(&a[i], &b[i], sizeof(Vec3)), 0) << i;
	}
}

TEST(MotionPath, SmoothedCopyIsWhatBuildGivesWithThatSigma) {
	const auto s = testing::bounces(3, 2.0, 40);
	MotionPath path;
	ASSERT_TRUE(path.build(s.times, s.points, 1.5, 2.0).ok());
	const std::vector<Vec3> own = path.projection_points();
	for (double sigma : {0.0, 2.0, 16.0, 1e9}) {
		MotionPath built;
		ASSERT_TRUE(built.build(s.times, s.points, 1.5, sigma).ok());
		MotionPath copy;
		ASSERT_TRUE(path.smoothed_copy(sigma, &copy).ok()) << sigma;
		ASSERT_EQ(std::memcmp(copy.arcs().data(), built.arcs().data(), built.size() * sizeof(double)), 0) << sigma;
		ASSERT_EQ(std::memcmp(copy.times().data(), built.times().data(), built.size() * sizeof(double)), 0) << sigma;
		expect_same_bits(copy.points(), built.points());
		expect_same_bits(copy.projection_points(), built.projection_points());
	}
	MotionPath copy;
	ASSERT_TRUE(path.smoothed_copy(0.0, &copy).ok());
	expect_same_bits(copy.projection_points(), path.points());
	expect_same_bits(path.projection_points(), own);
}

TEST(MotionPath, SmoothedCopyRefusesABadSigmaOrNoPath) {
	const auto s = testing::line(100.0, 1.0, 3);
	MotionPath path;
	MotionPath out;
	EXPECT_EQ(path.smoothed_copy(1.0, &out).code, Code::too_few);
	ASSERT_TRUE(path.build(s.times, s.points, 1.0, 0.0).ok());
	ASSERT_TRUE(out.build(s.times, s.points, 10.0, 0.0).ok());
	for (double sigma : {-1.0, std::nan(""), HUGE_VAL}) {
		const Status refused = path.smoothed_copy(sigma, &out);
		EXPECT_EQ(refused.code, Code::invalid_argument) << sigma;
		EXPECT_EQ(refused.message, "smoothing sigma must be zero or positive");
		EXPECT_EQ(out.size(), 11u) << "out untouched";
	}
}

// However much shorter than the spacing, a path keeps its two ends.
TEST(MotionPath, APathShorterThanItsSpacingHasItsTwoEnds) {
	for (const double length : {1e-10, 0.5, 1.0}) {
		MotionPath path;
		ASSERT_TRUE(path.build({0.0, 2.0}, {{0, 0, 0}, {length, 0, 0}}, 1.0, 0.0).ok()) << length;
		ASSERT_EQ(path.size(), 2u) << length;
		EXPECT_EQ(path.arcs()[0], 0.0);
		EXPECT_EQ(path.length(), length);
		EXPECT_EQ(path.end_time(), 2.0);
	}
}

// Input samples that fall inside the first spacing are kept like those of
// any other: a slow start keeps its timing.
TEST(MotionPath, SamplesInsideTheFirstSpacingAreKept) {
	MotionPath path;
	ASSERT_TRUE(path.build({0.0, 1.0, 1.1, 1.2, 4.0}, {{0, 0, 0}, {0.1, 0, 0}, {0.2, 0, 0}, {0.3, 0, 0}, {5, 0, 0}}, 1.0, 0.0).ok());
	EXPECT_EQ(path.arcs()[1], 0.1);
	EXPECT_EQ(path.time_at(0.1), 1.0);
}

// Smoothed, the ends keep their place bit for bit (a -0.0 too).
TEST(MotionPath, SmoothedEndsAreThePathsOwnBitForBit) {
	MotionPath path;
	ASSERT_TRUE(path.build({0.0, 1.0, 2.0}, {{-0.0, 0, 0}, {-20, 10, 0}, {-40, 0, 0}}, 1.0, 4.0).ok());
	const Vec3 first = path.projection_points().front();
	const Vec3 own = path.points().front();
	EXPECT_EQ(std::memcmp(&first, &own, sizeof(Vec3)), 0);
	EXPECT_TRUE(std::signbit(own.x)) << "the start is at -0.0";
}

TEST(MotionPath, SpacingIsSpatialNotTemporal) {
	// The feature moves 90 px in the first second and 10 px in the next.
	MotionPath path;
	ASSERT_TRUE(path.build({0.0, 1.0, 2.0}, {{0, 0, 0}, {90, 0, 0}, {100, 0, 0}}, 10.0, 0.0).ok());
	ASSERT_EQ(path.size(), 11u);
	EXPECT_NEAR(path.times()[1], 1.0 / 9.0, 1e-12);
	EXPECT_NEAR(path.times()[9], 1.0, 1e-12);
	EXPECT_NEAR(path.times()[10], 2.0, 1e-12);
}

TEST(MotionPath, TimesNonDecreasingAndArcAtTimeInverts) {
	const auto s = testing::bounces(4, 3.0, 60);
	MotionPath path;
	ASSERT_TRUE(path.build(s.times, s.points, 2.0, 0.0).ok());
	for (std::size_t i = 1; i < path.size(); ++i) {
		EXPECT_LE(path.times()[i - 1], path.times()[i]);
	}
	for (double t = 0.0; t <= 3.0; t += 0.07) {
		EXPECT_NEAR(path.time_at(path.arc_at_time(t)), t, 1e-9);
	}
}

TEST(MotionPath, HoldFitsInsideOneSpacing) {
	// Still from t=1 to t=2, then moves again: the hold has no length, so the
	// resampled path passes its whole duration within one spacing, starting at
	// the arrival time.
	MotionPath path;
	ASSERT_TRUE(path.build({0, 1, 2, 3}, {{0, 0, 0}, {10, 0, 0}, {10, 0, 0}, {20, 0, 0}}, 1.0, 0.0).ok());
	EXPECT_NEAR(path.time_at(10.0), 1.0, 1e-12);
	EXPECT_NEAR(path.arc_at_time(1.5), 10.0, 1.0);
	EXPECT_GE(path.time_at(11.0), 2.0);
	EXPECT_NEAR(path.time_at(15.0), 2.5, 1e-12);
}

TEST(MotionPath, SmoothingMovesOnlyProjectionPoints) {
	const auto s = testing::bounces(3, 3.0, 40);
	MotionPath plain;
	MotionPath smooth;
	ASSERT_TRUE(plain.build(s.times, s.points, 1.0, 0.0).ok());
	ASSERT_TRUE(smooth.build(s.times, s.points, 1.0, 8.0).ok());
	ASSERT_EQ(plain.size(), smooth.size());
	EXPECT_EQ(plain.times(), smooth.times());
	// At a cusp (the floor between bounces) smoothing lifts the point.
	const double cusp = plain.arc_at_time(1.0);
	const std::size_t i = plain.segment_at(cusp);
	EXPECT_LT(smooth.projection_points()[i].y, plain.points()[i].y - 1.0);
	// Ends stay on the feature.
	EXPECT_DOUBLE_EQ(smooth.projection_points().front().x, plain.points().front().x);
	EXPECT_DOUBLE_EQ(smooth.projection_points().back().y, plain.points().back().y);
}

// segment_near finds what segment_at finds, from any hint, on a path with
// holds (runs of equal arc lengths) and below and past its ends; point_near
// and time_near are point_at and time_at bit for bit.
TEST(MotionPath, SegmentNearIsSegmentAtFromAnyHint) {
	testing::Samples s;
	for (int i = 0; i <= 400; ++i) {
		// Moving, standing still for a while off the spacing's grid (the held
		// samples are kept, all at one arc length), moving on slowly.
		const double x = i < 100 ? 2.01 * i : (i < 200 ? 201.5 : 201.5 + 0.3 * (i - 199));
		s.times.push_back(i / 100.0);
		s.points.push_back({x, 0.0, 0.0});
	}
	MotionPath path;
	ASSERT_TRUE(path.build(s.times, s.points, 1.0, 0.0).ok());
	const auto &arcs = path.arcs();
	std::vector<double> queries = {-5.0, 0.0, path.length(), path.length() + 3.0, 1e300, -1e300};
	for (std::size_t i = 0; i < arcs.size(); ++i) {
		queries.push_back(arcs[i]);
		if (i + 1 < arcs.size()) {
			queries.push_back(0.5 * (arcs[i] + arcs[i + 1]));
		}
	}
	bool held = false;
	for (std::size_t i = 1; i < arcs.size(); ++i) {
		held = held || arcs[i] == arcs[i - 1];
	}
	ASSERT_TRUE(held) << "no run of equal arc lengths to test on";
	int checked = 0;
	for (const double q : queries) {
		for (std::size_t hint = 0; hint < arcs.size() + 2; hint += 7) {
			ASSERT_EQ(path.segment_near(q, hint), path.segment_at(q)) << "s " << q << " hint " << hint;
			const Vec3 a = path.point_near(q, hint);
			const Vec3 b = path.point_at(q);
			ASSERT_EQ(std::memcmp(&a, &b, sizeof(Vec3)), 0) << q;
			const double ta = path.time_near(q, hint);
			const double tb = path.time_at(q);
			ASSERT_EQ(std::memcmp(&ta, &tb, sizeof(double)), 0) << q;
			++checked;
		}
	}
	EXPECT_GT(checked, 1000);
	EXPECT_TRUE(std::isnan(path.time_near(std::nan(""), 3)));
	EXPECT_TRUE(std::isnan(path.point_near(std::nan(""), 3).x));
}

// The chords are what they promise, smoothed or not: the running length of
// the straight lines between projection points.
TEST(MotionPath, ProjectionChordsMeasureTheProjectedPoints) {
	const auto s = testing::bounces(3, 3.0, 40);
	for (const double sigma : {0.0, 8.0}) {
		MotionPath path;
		ASSERT_TRUE(path.build(s.times, s.points, 1.0, sigma).ok());
		const auto &chords = path.projection_chords();
		const auto &pts = path.projection_points();
		ASSERT_EQ(chords.size(), path.size());
		EXPECT_EQ(chords[0], 0.0);
		for (std::size_t i = 1; i < chords.size(); ++i) {
			EXPECT_NEAR(chords[i] - chords[i - 1], length(pts[i] - pts[i - 1]), 1e-9) << sigma << " " << i;
		}
		MotionPath copy;
		ASSERT_TRUE(path.smoothed_copy(16.0, &copy).ok());
		const auto &copied = copy.projection_points();
		for (std::size_t i = 1; i < copied.size(); ++i) {
			EXPECT_NEAR(copy.projection_chords()[i] - copy.projection_chords()[i - 1], length(copied[i] - copied[i - 1]), 1e-9);
		}
	}
}

TEST(MotionPath, RejectsBadInput) {
	MotionPath path;
	EXPECT_EQ(path.build({}, {}, 1.0, 0.0).code, Code::too_few);
	EXPECT_EQ(path.build({0.0}, {{0, 0, 0}}, 1.0, 0.0).code, Code::too_few);
	EXPECT_EQ(path.build({0.0, 1.0}, {{0, 0, 0}}, 1.0, 0.0).code, Code::invalid_argument);
	EXPECT_EQ(path.build({0.0, 1.0}, {{0, 0, 0}, {0, 0, 0}}, 1.0, 0.0).code, Code::zero_length);
	EXPECT_EQ(path.build({1.0, 0.0}, {{0, 0, 0}, {1, 0, 0}}, 1.0, 0.0).code, Code::unsorted);
	const double nan = std::numeric_limits<double>::quiet_NaN();
	const double inf = std::numeric_limits<double>::infinity();
	EXPECT_EQ(path.build({0.0, nan}, {{0, 0, 0}, {1, 0, 0}}, 1.0, 0.0).code, Code::not_finite);
	EXPECT_EQ(path.build({0.0, 1.0}, {{0, 0, 0}, {inf, 0, 0}}, 1.0, 0.0).code, Code::not_finite);
	EXPECT_EQ(path.build({0.0, 1.0}, {{0, 0, 0}, {1, 0, 0}}, 0.0, 0.0).code, Code::invalid_argument);
	EXPECT_EQ(path.build({0.0, 1.0}, {{0, 0, 0}, {1, 0, 0}}, 1.0, -1.0).code, Code::invalid_argument);
	EXPECT_FALSE(path.build({1.0, 0.0}, {{0, 0, 0}, {1, 0, 0}}, 1.0, 0.0).message.empty());
}

} // namespace
} // namespace dragimation
