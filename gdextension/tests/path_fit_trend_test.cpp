#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/path_fit_trend.h"
#include "test_paths.h"

namespace dragimation {
namespace {

// A straight path, 100 px per second of source time, 2 s long.
MotionPath line() {
	testing::Samples s;
	for (int i = 0; i <= 200; ++i) {
		s.times.push_back(i / 100.0);
		s.points.push_back({static_cast<double>(i), 0.0, 0.0});
	}
	MotionPath path;
	EXPECT_TRUE(path.build(s.times, s.points, 1.0, 0.0).ok());
	return path;
}

// Source time at playback time t: slow (0.5) for 1 s, then fast (1.5).
double paced(double t) {
	return t < 1.0 ? 0.5 * t : 0.5 + 1.5 * (t - 1.0);
}

TEST(PathFitTrend, JitterVarianceIsMeasuredFromSecondDifferences) {
	std::mt19937 rng(7);
	std::normal_distribution<double> noise(0.0, 2.0);
	std::vector<Vec3> cursors;
	for (int i = 0; i < 4000; ++i) {
		cursors.push_back({i * 0.5 + noise(rng), 100.0 + noise(rng), 0.0});
	}
	EXPECT_NEAR(jitter_variance(cursors), 4.0, 0.4);
	std::vector<Vec3> steady;
	for (int i = 0; i < 100; ++i) {
		steady.push_back({i * 0.5, 0.0, 0.0});
	}
	EXPECT_NEAR(jitter_variance(steady), 0.0, 1e-12);
	EXPECT_EQ(jitter_variance({{0, 0, 0}, {1, 0, 0}}), 0.0);
	EXPECT_EQ(jitter_variance({{0, 0, 0}, {NAN, 0, 0}, {1, 0, 0}}), 0.0);
}

TEST(PathFitTrend, PiecewiseLinearDataIsKept) {
	std::vector<double> t;
	std::vector<double> y;
	for (int i = 0; i <= 240; ++i) {
		t.push_back(i / 120.0);
		y.push_back(paced(t.back()));
	}
	// The l1 penalty shrinks the one change of pace, by as much as lambda
	// says (1e-4 s^2: 3 ms; 1e-6: within the solver's tolerance), no more.
	const std::vector<double> x = trend_filter(t, y, 1e-4);
	const std::vector<double> fine = trend_filter(t, y, 1e-6);
	ASSERT_EQ(x.size(), y.size());
	ASSERT_EQ(fine.size(), y.size());
	for (std::size_t i = 0; i < x.size(); ++i) {
		EXPECT_NEAR(x[i], y[i], 4e-3) << "value " << i;
		EXPECT_NEAR(fine[i], y[i], 5e-4) << "value " << i;
	}
}

// The point of the filter: noisy source times of a two-pace performance come
// out nearer the truth, and the change of pace stays where it was.
TEST(PathFitTrend, NoisyPaceComesCloserToTheTruth) {
	std::mt19937 rng(11);
	std::normal_distribution<double> noise(0.0, 0.02);
	std::vector<double> t;
	std::vector<double> y;
	std::vector<double> truth;
	for (int i = 0; i <= 240; ++i) {
		t.push_back(i / 120.0);
		truth.push_back(paced(t.back()));
		y.push_back(truth.back() + noise(rng));
	}
	const std::vector<double> x = trend_filter(t, y, 2.0 * 0.02 * 0.02);
	double before = 0.0;
	double after = 0.0;
	for (std::size_t i = 0; i < x.size(); ++i) {
		before += std::abs(y[i] - truth[i]);
		after += std::abs(x[i] - truth[i]);
	}
	EXPECT_LT(after, 0.4 * before);
	// At the change of pace (t = 1 s), where it is weakest, it is still
	// nearer than the noise's sigma.
	EXPECT_NEAR(x[120], truth[120], 0.75 * 0.02);
}

TEST(PathFitTrend, BadInputLeavesTheValuesAsTheyWere) {
	const std::vector<double> y{0.0, 0.1, 0.3, 0.2, 0.5};
	EXPECT_EQ(trend_filter({0, 1, 2, 3, 4}, y, 0.0), y);
	// Unchanged is bit for bit: a -0.0 stays one.
	EXPECT_TRUE(std::signbit(trend_filter({0, 1, 2, 3, 4}, {-0.0, 0.3, 0.1, 0.2, 0.5}, 0.0)[0]));
	EXPECT_EQ(trend_filter({0, 1, 2, 3, 4}, y, NAN), y);
	EXPECT_EQ(trend_filter({0, 1, 2, 3}, y, 1.0), y);
	EXPECT_EQ(trend_filter({0, 1, 1, 3, 4}, y, 1.0), y);
	EXPECT_EQ(trend_filter({0, 1, 2, NAN, 4}, y, 1.0), y);
	EXPECT_EQ(trend_filter({0, 1, 2}, {0.0, 0.1, 0.2}, 1.0), (std::vector<double>{0.0, 0.1, 0.2}));
	const std::vector<double> with_nan{0.0, 0.1, NAN, 0.2, 0.5};
	const std::vector<double> out = trend_filter({0, 1, 2, 3, 4}, with_nan, 1.0);
	ASSERT_EQ(out.size(), with_nan.size());
	EXPECT_TRUE(std::isnan(out[2]));
}

// Two events a microsecond apart (event_timing.gd keeps the order that way
// when a burst's times collide) make one row of the system very stiff: the
// result stays finite and near the data.
TEST(PathFitTrend, EventsAMicrosecondApartStayFinite) {
	std::mt19937 rng(5);
	std::normal_distribution<double> noise(0.0, 0.02);
	std::vector<double> t;
	std::vector<double> y;
	for (int i = 0; i <= 120; ++i) {
		t.push_back(i / 120.0 + (i > 60 ? 1e-6 - 1.0 / 120.0 : 0.0));
		y.push_back(paced(t.back()) + noise(rng));
	}
	ASSERT_GT(t[61], t[60]);
	const std::vector<double> x = trend_filter(t, y, 2.0 * 0.02 * 0.02);
	ASSERT_EQ(x.size(), y.size());
	for (std::size_t i = 0; i < x.size(); ++i) {
		ASSERT_TRUE(std::isfinite(x[i])) << "value " << i;
		EXPECT_NEAR(x[i], paced(t[i]), 0.06) << "value " << i;
	}
}

TEST(PathFitTrend, TimesKeepThePressAndTheLastEventAndStayOnThePath) {
	const MotionPath path = line();
	std::mt19937 rng(3);
	std::normal_distribution<double> noise(0.0, 2.0);
	std::vector<double> times;
	std::vector<double> arcs;
	for (int i = 0; i <= 180; ++i) {
		times.push_back(i / 120.0);
		arcs.push_back(std::clamp(100.0 * paced(times.back()) + (i > 0 ? noise(rng) : 0.0), 0.0, path.length()));
	}
	arcs.back() = path.length();
	const std::vector<double> out = trend_times(path, times, arcs, 2.0, 4.0);
	ASSERT_EQ(out.size(), arcs.size());
	EXPECT_EQ(out.front(), path.time_at(arcs.front()));
	EXPECT_EQ(out.back(), path.end_time());
	double before = 0.0;
	double after = 0.0;
	for (std::size_t i = 0; i < out.size(); ++i) {
		EXPECT_GE(out[i], path.start_time());
		EXPECT_LE(out[i], path.end_time());
		before += std::abs(path.time_at(arcs[i]) - paced(times[i]));
		after += std::abs(out[i] - paced(times[i]));
	}
	EXPECT_LT(after, 0.6 * before);
}

TEST(PathFitTrend, ASteadyHandOrNoStiffnessIsLeftAsItIs) {
	const MotionPath path = line();
	std::vector<double> times;
	std::vector<double> arcs;
	for (int i = 0; i <= 100; ++i) {
		times.push_back(i / 120.0);
		arcs.push_back(100.0 * paced(times.back()) + (i % 2 == 0 ? 0.4 : -0.4));
	}
	std::vector<double> plain;
	for (const double a : arcs) {
		plain.push_back(path.time_at(a));
	}
	// Jitter within kSteadyVariance (a mouse's whole pixels) is not filtered.
	EXPECT_EQ(trend_times(path, times, arcs, 2.0, kSteadyVariance), plain);
	EXPECT_EQ(trend_times(path, times, arcs, 0.0, 4.0), plain);
	EXPECT_EQ(trend_times(path, times, arcs, NAN, 4.0), plain);
	EXPECT_EQ(trend_times(path, {0.0, 1.0}, arcs, 2.0, 4.0), plain);
	EXPECT_NE(trend_times(path, times, arcs, 2.0, 4.0), plain);
}

// A rest (no events for a while) is a stop and a start: the stretches either
// side are filtered apart, so neither corner is rounded off. Exact events
// (told they shake, so the filter is on): each stretch is one pace and comes
// back as it was (filtered across the rest, the corners came out rounded
// by up to 5.6 ms).
TEST(PathFitTrend, ARestSplitsTheStretches) {
	const MotionPath path = line();
	std::vector<double> times;
	std::vector<double> arcs;
	for (int i = 0; i <= 60; ++i) {
		times.push_back(i / 120.0);
		arcs.push_back(100.0 * times.back());
	}
	for (int i = 1; i <= 60; ++i) {
		times.push_back(1.5 + i / 120.0);
		arcs.push_back(50.0 + 100.0 * i / 120.0);
	}
	const std::vector<double> out = trend_times(path, times, arcs, 2.0, 4.0);
	ASSERT_EQ(out.size(), arcs.size());
	for (std::size_t i = 0; i < out.size(); ++i) {
		EXPECT_NEAR(out[i], path.time_at(arcs[i]), 1e-3) << "event " << i;
	}
}

} // namespace
} // namespace dragimation
