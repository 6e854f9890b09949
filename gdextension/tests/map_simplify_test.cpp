#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/map_simplify.h"
#include "core/time_map.h"

using namespace dragimation;

namespace {

// A finalized map of an ease acted over seconds at rate tuples per second,
// source wiggling by up to noise, held for 0.3 s at source 1.0.
TimeMap acted(double rate, double noise, unsigned seed) {
	std::mt19937 rng(seed);
	std::uniform_real_distribution<double> wiggle(-noise, noise);
	TimeMap m;
	double s = 0.0;
	const int n = static_cast<int>(6.0 * rate);
	for (int i = 0; i <= n; ++i) {
		const double p = 6.0 * i / n;
		if (p >= 2.4 && p <= 2.7) {
			EXPECT_TRUE(m.add(1.0, p).ok());
			s = 1.0;
			continue;
		}
		const double t = p < 2.4 ? p : p - 0.3;
		const double want = 5.0 * (0.5 - 0.5 * std::cos(M_PI * t / 5.7));
		s = std::min(5.0, std::max(s, (p < 2.4 ? std::min(want, 1.0) : std::max(want, 1.0)) + wiggle(rng)));
		if (p < 2.4) {
			s = std::min(s, 1.0);
		}
		EXPECT_TRUE(m.add(s, p).ok());
	}
	EXPECT_TRUE(m.finalize(0.0, 5.0, 1.0).ok());
	return m;
}

double worst_error(const TimeMap &a, const TimeMap &b) {
	double worst = 0.0;
	for (int i = 0; i <= 50000; ++i) {
		const double s = 5.0 * i / 50000.0;
		worst = std::max(worst, std::fabs(a.playback_at(s) - b.playback_at(s)));
	}
	for (double s : b.source()) {
		worst = std::max(worst, std::fabs(a.playback_at(s) - b.playback_at(s)));
	}
	return worst;
}

} // namespace

TEST(MapSimplify, StaysWithinTheToleranceEverywhere) {
	for (double noise : {0.0, 1e-5, 1e-3}) {
		const TimeMap exact = acted(1000.0, noise, 3);
		TimeMap simple;
		ASSERT_TRUE(simplify_map(exact, 1e-4, 1e-7, &simple).ok());
		EXPECT_LE(worst_error(simple, exact), 1e-4) << "noise " << noise;
		EXPECT_LT(simple.size(), exact.size()) << "noise " << noise;
		EXPECT_TRUE(simple.finalized());
	}
}

TEST(MapSimplify, KeepsTheEndsHoldsAndTheIdentityExactly) {
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 0.5, 1.0, 1.2, 1.2, 1.5, 2.0}, {0.0, 0.5, 1.00001, 1.20001, 1.7, 2.0, 2.5}).ok());
	TimeMap simple;
	ASSERT_TRUE(simplify_map(m, 1e-3, 0.0, &simple).ok());
	EXPECT_EQ(simple.source().front(), 0.0);
	EXPECT_EQ(simple.playback().back(), 2.5);
	EXPECT_EQ(simple.playback_at(0.5), 0.5) << "a tuple where playback equals source";
	EXPECT_EQ(simple.playback_at(1.2), 1.20001) << "a hold's arrival";
	EXPECT_EQ(simple.source_at(1.6), 1.2) << "and the hold itself";
	EXPECT_LE(worst_error(simple, m), 1e-3);
}

// A tuple exactly where the line through its neighbours passes is not
// needed, even at a tolerance of 0: a straight map keeps its two ends.
TEST(MapSimplify, AStraightMapKeepsItsEndsAtAToleranceOfZero) {
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({1.0, 2.0, 3.0, 4.0, 5.0}, {2.0, 4.0, 6.0, 8.0, 10.0}).ok());
	TimeMap simple;
	ASSERT_TRUE(simplify_map(m, 0.0, 0.0, &simple).ok());
	EXPECT_EQ(simple.source(), (std::vector<double>{1.0, 5.0}));
	EXPECT_EQ(simple.playback(), (std::vector<double>{2.0, 10.0}));
}

TEST(MapSimplify, RoundsToTheResolutionOnlyWhereThatStaysWithin) {
	const TimeMap exact = acted(1000.0, 1e-5, 4);
	TimeMap simple;
	ASSERT_TRUE(simplify_map(exact, 1e-4, 1e-7, &simple).ok());
	int rounded = 0;
	int holds = 0;
	const std::vector<double> &ss = simple.source();
	for (std::size_t i = 0; i < simple.size(); ++i) {
		const bool hold = (i > 0 && ss[i - 1] == ss[i]) || (i + 1 < ss.size() && ss[i + 1] == ss[i]);
		// A hold's playback a hundred times finer.
		const double per = hold ? 1e9 : 1e7;
		const double p = simple.playback()[i];
		rounded += std::fabs(p * per - std::round(p * per)) < 1e-3 ? 1 : 0;
		holds += hold ? 1 : 0;
	}
	EXPECT_GT(holds, 0) << "the map has holds";
	EXPECT_EQ(rounded, static_cast<int>(simple.size())) << "every playback time on 0.1 us, a hold's on 1 ns";
	EXPECT_LE(worst_error(simple, exact), 1e-4);
	// A slope so steep that rounding a source time would move playback past
	// the tolerance: that source time is not rounded.
	TimeMap steep;
	ASSERT_TRUE(steep.assign_finalized({0.0, 1.00000003, 2.0}, {0.0, 1.0, 5001.0}).ok());
	TimeMap kept;
	ASSERT_TRUE(simplify_map(steep, 1e-4, 1e-7, &kept).ok());
	EXPECT_LE(worst_error(kept, steep), 1e-4);
}

TEST(MapSimplify, TheSizeFollowsTheTimingNotTheEventRate) {
	TimeMap at120;
	TimeMap at1000;
	ASSERT_TRUE(simplify_map(acted(120.0, 0.0, 5), 1e-4, 1e-7, &at120).ok());
	ASSERT_TRUE(simplify_map(acted(1000.0, 0.0, 5), 1e-4, 1e-7, &at1000).ok());
	EXPECT_LT(at1000.size(), at120.size() * 3 / 2 + 10) << at120.size() << " at 120 Hz, " << at1000.size();
}

TEST(MapSimplify, RefusesWhatItCannotDo) {
	TimeMap open;
	ASSERT_TRUE(open.add(0.0, 0.0).ok());
	TimeMap out;
	EXPECT_EQ(simplify_map(open, 1e-4, 0.0, &out).code, Code::not_finalized);
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0}, {0.0, 2.0}).ok());
	EXPECT_EQ(simplify_map(m, std::nan(""), 0.0, &out).code, Code::invalid_argument);
	EXPECT_EQ(simplify_map(m, 1e-4, -1.0, &out).code, Code::invalid_argument);
	ASSERT_TRUE(simplify_map(m, 1e-4, 0.0, &out).ok());
	EXPECT_EQ(out.source(), m.source()) << "two tuples stay as they are";
}
