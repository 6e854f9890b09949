// Random finalized maps for the tests of the record's encodings (map_pack,
// map_code): n random steps, one in ten a hold, and when simplified is true
// simplified within 0.1 ms so its times lie on the grid of steps a second
// where they can.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "core/map_simplify.h"
#include "core/time_map.h"

namespace dragimation::testing {

inline TimeMap random_map(unsigned seed, int n, bool simplified, double steps) {
	std::mt19937 rng(seed);
	std::uniform_real_distribution<double> step(1e-6, 2e-3);
	std::uniform_int_distribution<int> hold(0, 9);
	std::vector<double> s{0.0};
	std::vector<double> p{0.0};
	for (int i = 0; i < n; ++i) {
		s.push_back(hold(rng) == 0 ? s.back() : s.back() + step(rng));
		p.push_back(p.back() + step(rng));
	}
	TimeMap m;
	EXPECT_TRUE(m.assign_finalized(s, p).ok());
	if (simplified) {
		TimeMap out;
		EXPECT_TRUE(simplify_map(m, 1e-4, 1.0 / steps, &out).ok());
		return out;
	}
	return m;
}

inline bool same_bits(const std::vector<double> &a, const std::vector<double> &b) {
	return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

} // namespace dragimation::testing
