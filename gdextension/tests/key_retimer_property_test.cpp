// Bezier handles against the rule of key_retimer.h, computed here key by key
// on random keys and maps: an in-handle scales by how the spacing to the
// previous key changed, an out-handle by the spacing to the next; a key
// without that neighbour by the map's rate there (1 where the rate is not a
// positive number).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "core/key_retimer.h"
#include "core/time_map.h"

namespace dragimation {
namespace {

double rate_or_one(const TimeMap &map, double s) {
	const double r = map.rate_at(s);
	return r > 0.0 && std::isfinite(r) ? r : 1.0;
}

TEST(KeyRetimerProperty, HandlesScaleByTheirOwnSpacing) {
	std::mt19937 rng(77);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	for (int trial = 0; trial < 300; ++trial) {
		// A map that plays faster and slower by turns.
		std::vector<double> source{0.0};
		std::vector<double> playback{0.0};
		for (int i = 0; i < 6; ++i) {
			source.push_back(source.back() + 0.1 + unit(rng));
			playback.push_back(playback.back() + 0.05 + 2.0 * unit(rng));
		}
		TimeMap map;
		ASSERT_TRUE(map.assign_finalized(source, playback).ok());
		const std::size_t n = 1 + static_cast<std::size_t>(unit(rng) * 8.0);
		std::vector<double> old_times;
		double t = source.back() * unit(rng) * 0.5;
		for (std::size_t i = 0; i < n; ++i) {
			old_times.push_back(t);
			t += 0.01 + unit(rng);
		}
		std::vector<double> new_times;
		ASSERT_TRUE(retime_keys(map, old_times, {}, &new_times).ok());
		std::vector<double> in(n);
		std::vector<double> out(n);
		for (std::size_t i = 0; i < n; ++i) {
			in[i] = -0.5 * unit(rng);
			out[i] = 0.5 * unit(rng);
		}
		std::vector<double> in_scaled = in;
		std::vector<double> out_scaled = out;
		ASSERT_TRUE(scale_handles(map, old_times, new_times, &in_scaled, &out_scaled).ok());
		std::vector<double> in_only = in;
		std::vector<double> out_only = out;
		ASSERT_TRUE(scale_handles(map, old_times, new_times, &in_only, nullptr).ok());
		ASSERT_TRUE(scale_handles(map, old_times, new_times, nullptr, &out_only).ok());
		for (std::size_t i = 0; i < n; ++i) {
			const double in_ratio =
			        i > 0 ? (new_times[i] - new_times[i - 1]) / (old_times[i] - old_times[i - 1]) : rate_or_one(map, old_times[i]);
			const double out_ratio =
			        i + 1 < n ? (new_times[i + 1] - new_times[i]) / (old_times[i + 1] - old_times[i]) : rate_or_one(map, old_times[i]);
			EXPECT_NEAR(in_scaled[i], in[i] * in_ratio, 1e-12) << "trial " << trial << " key " << i << " of " << n;
			EXPECT_NEAR(out_scaled[i], out[i] * out_ratio, 1e-12) << "trial " << trial << " key " << i << " of " << n;
			EXPECT_EQ(in_only[i], in_scaled[i]);
			EXPECT_EQ(out_only[i], out_scaled[i]);
		}
	}
}

// A handle scaled past what a double holds is refused, whichever of the two
// lists it is in and whether the other is given.
TEST(KeyRetimerProperty, AHandleThatOverflowsIsRefused) {
	TimeMap map;
	ASSERT_TRUE(map.assign_finalized({0.0, 1.0, 2.0}, {0.0, 4.0, 8.0}).ok());
	const std::vector<double> old_times{0.0, 1.0, 2.0};
	const std::vector<double> new_times{0.0, 4.0, 8.0};
	for (std::size_t key = 0; key < 3; ++key) {
		std::vector<double> big(3, 1.0);
		big[key] = 1e308;
		std::vector<double> fine(3, 1.0);
		std::vector<double> in = big;
		EXPECT_EQ(scale_handles(map, old_times, new_times, &in, nullptr).code, Code::not_finite) << "in-handle of key " << key;
		in = big;
		std::vector<double> out = fine;
		EXPECT_EQ(scale_handles(map, old_times, new_times, &in, &out).code, Code::not_finite) << "in-handle of key " << key;
		out = big;
		EXPECT_EQ(scale_handles(map, old_times, new_times, nullptr, &out).code, Code::not_finite) << "out-handle of key " << key;
		out = big;
		in = fine;
		EXPECT_EQ(scale_handles(map, old_times, new_times, &in, &out).code, Code::not_finite) << "out-handle of key " << key;
	}
}

// A map so steep near its end that its rate rounds to zero: the handles of
// the keys without a neighbour there keep their length (rate 1), never
// collapse to nothing.
TEST(KeyRetimerProperty, ARateThatRoundsToZeroScalesByOne) {
	TimeMap map;
	ASSERT_TRUE(map.assign_finalized({0.0, 10.0}, {0.0, 5e-324}).ok());
	ASSERT_EQ(map.rate_at(5.0), 0.0);
	std::vector<double> in{-0.25};
	std::vector<double> out{0.25};
	ASSERT_TRUE(scale_handles(map, {5.0}, {5.0}, &in, &out).ok());
	EXPECT_EQ(in[0], -0.25);
	EXPECT_EQ(out[0], 0.25);
}

} // namespace
} // namespace dragimation
