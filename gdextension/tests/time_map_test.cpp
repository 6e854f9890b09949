#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "core/key_retimer.h"
#include "core/time_map.h"

namespace dragimation {
namespace {

TEST(TimeMap, ForwardOnlyRule) {
	TimeMap m;
	EXPECT_TRUE(m.add(0.5, 10.0).ok());
	EXPECT_TRUE(m.add(0.5, 10.1).ok()) << "a hold is valid";
	EXPECT_TRUE(m.add(0.9, 10.2).ok()) << "a jump is valid";
	EXPECT_EQ(m.add(0.8, 10.3).code, Code::not_monotonic);
	EXPECT_EQ(m.add(1.0, 10.2).code, Code::not_monotonic);
	EXPECT_EQ(m.add(std::nan(""), 11.0).code, Code::not_finite);
	EXPECT_EQ(m.size(), 3u);
}

TEST(TimeMap, FinalizeAlignsAndCoversTheRange) {
	// Acted from source 1 to 2 over playback 100..102 (twice as slow).
	TimeMap m;
	ASSERT_TRUE(m.add(1.0, 100.0).ok());
	ASSERT_TRUE(m.add(2.0, 102.0).ok());
	ASSERT_TRUE(m.finalize(0.0, 3.0, 1.0).ok());
	ASSERT_EQ(m.size(), 4u);
	EXPECT_EQ(m.source(), (std::vector<double>{0.0, 1.0, 2.0, 3.0}));
	EXPECT_EQ(m.playback(), (std::vector<double>{0.0, 1.0, 3.0, 4.0}));
	EXPECT_DOUBLE_EQ(m.playback_at(0.5), 0.5) << "before the acted range: unchanged";
	EXPECT_DOUBLE_EQ(m.playback_at(1.5), 2.0);
	EXPECT_DOUBLE_EQ(m.playback_at(2.5), 3.5) << "after: shifted by the dilation";
	EXPECT_DOUBLE_EQ(m.source_at(2.0), 1.5);
}

TEST(TimeMap, ActingSpeedScalesPlayback) {
	TimeMap m;
	ASSERT_TRUE(m.add(0.0, 5.0).ok());
	ASSERT_TRUE(m.add(1.0, 9.0).ok());
	ASSERT_TRUE(m.finalize(0.0, 1.0, 0.5).ok());
	EXPECT_DOUBLE_EQ(m.playback_at(1.0), 2.0) << "4 s acted at 0.5x play in 2 s";
}

TEST(TimeMap, HoldKeysPlayWhenReached) {
	TimeMap m;
	ASSERT_TRUE(m.add(0.0, 0.0).ok());
	ASSERT_TRUE(m.add(1.0, 1.0).ok());
	ASSERT_TRUE(m.add(1.0, 3.0).ok());
	ASSERT_TRUE(m.add(2.0, 4.0).ok());
	ASSERT_TRUE(m.finalize(0.0, 2.0, 1.0).ok());
	EXPECT_DOUBLE_EQ(m.playback_at(1.0), 1.0);
	EXPECT_DOUBLE_EQ(m.playback_at(1.5), 3.5);
	EXPECT_DOUBLE_EQ(m.source_at(2.0), 1.0);
}

bool same_bits(double a, double b) {
	return std::memcmp(&a, &b, sizeof(double)) == 0;
}

// A kept timing composes maps through source_at: an untouched part must come
// through bit for bit, as it does through playback_at.
TEST(TimeMap, SourceAtIsTheIdentityBitForBitWhereTheMapIs) {
	TimeMap m;
	// Untouched before 0.3, acted over [0.3, 0.7], untouched again from 0.9.
	ASSERT_TRUE(m.assign_finalized({0.3, 0.5, 0.9, 1.7}, {0.3, 0.8, 0.9, 1.7}).ok());
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> before(-50.0, 0.3);
	std::uniform_real_distribution<double> inside(0.9, 1.7);
	std::uniform_real_distribution<double> after(1.7, 1e6);
	for (int i = 0; i < 2000; ++i) {
		for (double p : {before(rng), inside(rng), after(rng)}) {
			ASSERT_TRUE(same_bits(m.source_at(p), p)) << std::hexfloat << p << " gave " << m.source_at(p);
		}
	}
	EXPECT_TRUE(same_bits(m.source_at(-HUGE_VAL), -HUGE_VAL));
	EXPECT_TRUE(same_bits(m.source_at(HUGE_VAL), HUGE_VAL));
	// An acted stretch still interpolates; a shifted end still extends.
	EXPECT_DOUBLE_EQ(m.source_at(0.55), 0.4);
	TimeMap shifted;
	ASSERT_TRUE(shifted.assign_finalized({0.0, 1.0}, {0.5, 1.5}).ok());
	EXPECT_DOUBLE_EQ(shifted.source_at(0.0), -0.5);
	EXPECT_DOUBLE_EQ(shifted.source_at(2.0), 1.5);
}

TEST(TimeMap, SourceAtATuplesPlaybackIsItsSourceExactly) {
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({-1.0, -0.0, 0.1, 0.7, 2.0}, {-1.0, 0.35, 0.6, 0.95, 3.0}).ok());
	for (std::size_t i = 0; i < m.size(); ++i) {
		EXPECT_TRUE(same_bits(m.source_at(m.playback()[i]), m.source()[i])) << i;
	}
	EXPECT_TRUE(std::signbit(m.source_at(0.35))) << "-0.0 stays -0.0";
}

TEST(TimeMap, RejectsBadFinalize) {
	TimeMap empty;
	EXPECT_EQ(empty.finalize(0, 1, 1).code, Code::too_few);
	TimeMap m;
	ASSERT_TRUE(m.add(0.5, 0.0).ok());
	EXPECT_EQ(m.finalize(0, 1, 0.0).code, Code::invalid_argument);
	EXPECT_EQ(m.finalize(1, 0, 1.0).code, Code::invalid_argument);
	EXPECT_EQ(m.finalize(0.6, 1, 1.0).code, Code::invalid_argument);
	EXPECT_TRUE(m.finalize(0, 1, 1.0).ok());
	EXPECT_FALSE(m.finalize(0, 1, 1.0).ok()) << "finalized once";
}

TEST(TimeMap, AssignFinalizedValidates) {
	TimeMap m;
	EXPECT_TRUE(m.assign_finalized({0, 1, 1, 2}, {0, 1, 2, 3}).ok());
	EXPECT_EQ(m.assign_finalized({0, 1}, {0}).code, Code::invalid_argument);
	EXPECT_EQ(m.assign_finalized({0, 2, 1}, {0, 1, 2}).code, Code::not_monotonic);
	EXPECT_EQ(m.assign_finalized({0, 1, 2}, {0, 1, 1}).code, Code::not_monotonic);
	EXPECT_EQ(m.assign_finalized({}, {}).code, Code::too_few);
	EXPECT_EQ(m.size(), 4u) << "a rejected map leaves the previous one";
}

TEST(KeyRetimer, MovesKeysToWhenThePerformanceReachedThem) {
	TimeMap m;
	ASSERT_TRUE(m.add(1.0, 0.0).ok());
	ASSERT_TRUE(m.add(2.0, 0.5).ok());
	ASSERT_TRUE(m.finalize(0.0, 4.0, 1.0).ok());
	std::vector<double> out;
	ASSERT_TRUE(retime_keys(m, {0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 4.0}, {}, &out).ok());
	const std::vector<double> expected{0.0, 0.5, 1.0, 1.25, 1.5, 2.5, 3.5};
	ASSERT_EQ(out.size(), expected.size());
	for (std::size_t i = 0; i < out.size(); ++i) {
		EXPECT_NEAR(out[i], expected[i], 1e-12);
	}
}

TEST(KeyRetimer, NeverCollapsesKeys) {
	TimeMap m;
	ASSERT_TRUE(m.add(0.0, 0.0).ok());
	ASSERT_TRUE(m.add(1.0, 1e-9).ok()); // a jump over the whole range
	ASSERT_TRUE(m.finalize(0.0, 1.0, 1.0).ok());
	std::vector<double> out;
	RetimeOptions o;
	o.min_separation = 1e-4;
	ASSERT_TRUE(retime_keys(m, {0.0, 0.25, 0.5, 1.0}, o, &out).ok());
	for (std::size_t i = 1; i < out.size(); ++i) {
		EXPECT_GE(out[i] - out[i - 1], 1e-4 - 1e-12);
	}
}

TEST(KeyRetimer, SnapPushesCollidingKeysToTheNextFrame) {
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0}, {0.0, 0.1}).ok());
	std::vector<double> out;
	RetimeOptions o;
	o.snap_step = 1.0 / 30.0;
	ASSERT_TRUE(retime_keys(m, {0.0, 0.1, 0.2, 1.0}, o, &out).ok());
	ASSERT_EQ(out.size(), 4u);
	EXPECT_NEAR(out[0], 0.0, 1e-12);
	EXPECT_NEAR(out[1], 1.0 / 30.0, 1e-12);
	EXPECT_NEAR(out[2], 2.0 / 30.0, 1e-12);
	EXPECT_NEAR(out[3], 3.0 / 30.0, 1e-12);
}

TEST(KeyRetimer, SnapLeavesKeysTheMapLeavesInPlace) {
	// Identity up to 1 s (a part re-acted after it), then twice as slow.
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0, 2.0}, {0.0, 1.0, 3.0}).ok());
	std::vector<double> out;
	RetimeOptions o;
	o.snap_step = 0.1;
	ASSERT_TRUE(retime_keys(m, {0.0, 0.23, 0.26, 1.0, 1.52}, o, &out).ok());
	ASSERT_EQ(out.size(), 5u);
	EXPECT_EQ(out[0], 0.0);
	EXPECT_EQ(out[1], 0.23) << "off the grid, but the map leaves it: exactly where it was";
	EXPECT_EQ(out[2], 0.26) << "within a frame of the key before, neither moved";
	EXPECT_EQ(out[3], 1.0);
	EXPECT_NEAR(out[4], 2.0, 1e-12) << "2.04 snapped to the frame";
}

// Found by the kept timing's model-based test: a snapped key landing a
// rounding error below a key the map leaves in place must not be kept that
// close (Godot merges keys within 1e-5 of their time).
TEST(KeyRetimer, SnapPushesAKeptKeyTheKeyBeforeLandsOn) {
	const double kept = std::nextafter(7 * 0.1, 1.0);
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 0.52, kept}, {0.0, 0.69, kept}).ok());
	std::vector<double> out;
	RetimeOptions o;
	o.relative_separation = 1.05e-5;
	o.snap_step = 0.1;
	ASSERT_TRUE(retime_keys(m, {0.52, kept}, o, &out).ok());
	ASSERT_EQ(out.size(), 2u);
	EXPECT_NEAR(out[0], 0.7, 1e-12);
	EXPECT_NEAR(out[1], 0.8, 1e-12) << "pushed to the next free frame";
}

// Found by a reader of the change: with a fine snap step late in a long
// clip a frame is shorter than the gap Godot keeps between two keys there
// (1e-5 of the time), so two keys a frame apart would be merged into one.
TEST(KeyRetimer, SnapKeepsKeysTheGapGodotNeedsApartWhereFramesAreShorter) {
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 500.0}, {0.0, 250.0}).ok());
	std::vector<double> out;
	RetimeOptions o;
	o.relative_separation = 1.05e-5;
	o.snap_step = 0.001;
	// 400 s and 400.0005 s both land near 200 s, a frame or less apart.
	ASSERT_TRUE(retime_keys(m, {100.0, 400.0, 400.0005, 400.001}, o, &out).ok());
	ASSERT_EQ(out.size(), 4u);
	EXPECT_NEAR(out[1], 200.0, 1e-9);
	for (std::size_t i = 1; i < out.size(); ++i) {
		EXPECT_GE(out[i] - out[i - 1], 1.05e-5 * out[i] - 1e-12) << "key " << i;
		EXPECT_NEAR(std::round(out[i] / 0.001) * 0.001, out[i], 1e-9) << "key " << i << " on the grid";
	}
}

TEST(KeyRetimer, RejectsBadKeys) {
	TimeMap unfinalized;
	std::vector<double> out{42.0};
	EXPECT_EQ(retime_keys(unfinalized, {0.0}, {}, &out).code, Code::not_finalized);
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0}, {0.0, 2.0}).ok());
	EXPECT_EQ(retime_keys(m, {0.0, 0.0}, {}, &out).code, Code::unsorted);
	EXPECT_EQ(retime_keys(m, {0.5, 0.2}, {}, &out).code, Code::unsorted);
	EXPECT_EQ(retime_keys(m, {std::nan("")}, {}, &out).code, Code::not_finite);
	EXPECT_EQ(out, std::vector<double>{42.0}) << "output untouched on failure";
	EXPECT_TRUE(retime_keys(m, {}, {}, &out).ok());
	EXPECT_TRUE(out.empty());
}

TEST(KeyRetimer, HandlesScaleWithSpacing) {
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0, 2.0}, {0.0, 2.0, 2.5}).ok());
	const std::vector<double> old_t{0.0, 1.0, 2.0};
	std::vector<double> new_t;
	ASSERT_TRUE(retime_keys(m, old_t, {}, &new_t).ok());
	std::vector<double> in{-0.1, -0.2, -0.3};
	std::vector<double> outh{0.1, 0.2, 0.3};
	scale_handles(m, old_t, new_t, &in, &outh);
	EXPECT_NEAR(in[1], -0.4, 1e-12) << "spacing to the previous key doubled";
	EXPECT_NEAR(outh[1], 0.1, 1e-12) << "spacing to the next key halved";
	EXPECT_NEAR(outh[0], 0.2, 1e-12);
	EXPECT_NEAR(in[2], -0.15, 1e-12);
}

// Property: random animations under random monotonic maps.
TEST(KeyRetimerProperty, RandomAnimations) {
	std::mt19937 rng(1234);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	for (int trial = 0; trial < 300; ++trial) {
		const int n = 1 + static_cast<int>(unit(rng) * 60);
		std::vector<double> keys;
		double t = unit(rng);
		for (int i = 0; i < n; ++i) {
			keys.push_back(t);
			t += 0.001 + unit(rng) * 0.5;
		}
		const double length = t;

		TimeMap identity;
		ASSERT_TRUE(identity.add(0.0, 0.0).ok());
		ASSERT_TRUE(identity.add(length, length).ok());
		ASSERT_TRUE(identity.finalize(0.0, length, 1.0).ok());
		std::vector<double> same;
		ASSERT_TRUE(retime_keys(identity, keys, {}, &same).ok());
		ASSERT_EQ(same.size(), keys.size());
		for (int i = 0; i < n; ++i) {
			EXPECT_NEAR(same[i], keys[i], 1e-12);
		}

		TimeMap m;
		double s = unit(rng) * length * 0.3;
		double p = 10.0 * unit(rng);
		const double end = length - unit(rng) * length * 0.3;
		while (s < end) {
			ASSERT_TRUE(m.add(s, p).ok());
			s += unit(rng) < 0.1 ? 0.0 : unit(rng) * 0.2; // holds included
			p += 0.001 + unit(rng) * 0.1;
		}
		ASSERT_TRUE(m.finalize(0.0, length, 0.5 + unit(rng)).ok());
		std::vector<double> out;
		ASSERT_TRUE(retime_keys(m, keys, {}, &out).ok());
		ASSERT_EQ(out.size(), keys.size());
		for (int i = 0; i < n; ++i) {
			if (i > 0) {
				EXPECT_GT(out[i], out[i - 1]);
			}
			// Round trip: the forward map brings each new time back to its key,
			// unless min separation had to push it.
			if (i == 0 || out[i] - out[i - 1] > 2e-4) {
				EXPECT_NEAR(m.source_at(out[i]), keys[i], 1e-9) << "trial " << trial << " key " << i;
			}
		}
	}
}

} // namespace
} // namespace dragimation
