#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/map_compose.h"
#include "core/time_map.h"

using namespace dragimation;

namespace {

TimeMap map_of(const std::vector<double> &s, const std::vector<double> &p) {
	TimeMap m;
	EXPECT_TRUE(m.assign_finalized(s, p).ok());
	return m;
}

} // namespace

TEST(MapCompose, IsOneTimingAfterTheOther) {
	std::mt19937 rng(11);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	for (int trial = 0; trial < 200; ++trial) {
		std::vector<double> maps[4];
		for (int k = 0; k < 2; ++k) {
			double s = 0.0;
			double p = 0.0;
			maps[2 * k].push_back(s);
			maps[2 * k + 1].push_back(p);
			for (int i = 0; i < 1 + static_cast<int>(unit(rng) * 8); ++i) {
				s += unit(rng) < 0.2 ? 0.0 : unit(rng);
				p += 0.01 + unit(rng);
				maps[2 * k].push_back(s);
				maps[2 * k + 1].push_back(p);
			}
		}
		const TimeMap first = map_of(maps[0], maps[1]);
		const TimeMap then = map_of(maps[2], maps[3]);
		TimeMap both;
		ASSERT_TRUE(compose_maps(first, then, &both).ok());
		for (int i = 0; i <= 200; ++i) {
			const double s = 5.0 * i / 200.0;
			const double x = first.playback_at(s);
			// Where first lands exactly on a hold of then, the first arrival.
			EXPECT_NEAR(both.playback_at(s), then.playback_at(x), 1e-9) << "trial " << trial << " at " << s;
		}
	}
}

TEST(MapCompose, KeepsHoldsOfEither) {
	const TimeMap first = map_of({0.0, 1.0, 1.0, 2.0}, {0.0, 1.0, 1.5, 2.5});
	const TimeMap then = map_of({0.0, 2.0, 2.0, 3.0}, {0.0, 2.0, 3.0, 4.0});
	TimeMap both;
	ASSERT_TRUE(compose_maps(first, then, &both).ok());
	EXPECT_DOUBLE_EQ(both.source_at(1.25), 1.0) << "first's hold";
	EXPECT_DOUBLE_EQ(both.source_at(2.5), 1.5) << "then's hold, at first's source there";
}

// Found by the kept timing's model-based test: a break of first a rounding
// error past a hold of then gave two tuples at one playback time.
TEST(MapCompose, ABreakAnUlpPastAHoldIsDropped) {
	const double past = std::nextafter(0.5, 1.0);
	const TimeMap first = map_of({0.0, 1.0}, {0.0, past});
	const TimeMap then = map_of({0.0, 0.5, 0.5, 2.0}, {0.0, 0.5, 1.0, 2.5});
	TimeMap both;
	ASSERT_TRUE(compose_maps(first, then, &both).ok());
	EXPECT_NEAR(both.source_at(0.75), 1.0, 1e-9);
}

TEST(MapCompose, RefusesWhatAMapMayNotBe) {
	TimeMap open;
	ASSERT_TRUE(open.add(0.0, 0.0).ok());
	const TimeMap m = map_of({0.0, 1.0}, {0.0, 2.0});
	TimeMap out;
	EXPECT_EQ(compose_maps(open, m, &out).code, Code::not_finalized);
	EXPECT_EQ(compose_maps(m, map_of({1.0, 2.0}, {0.5, 3.0}), &out).code, Code::invalid_data) << "a timing that starts the clip before 0";
}
