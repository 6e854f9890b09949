// The time map's lookups against references written here, on random maps
// with holds (a source time kept while playback goes on), jumps and
// stretches that touch the diagonal: each reference is the definition in
// time_map.h computed the plain way, by a scan over every stretch.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/time_map.h"

namespace dragimation {
namespace {

struct Tuples {
	std::vector<double> source;
	std::vector<double> playback;
};

// Random finalized tuples: source non-decreasing (holds included), playback
// strictly increasing, now and then a tuple on the diagonal.
Tuples random_tuples(std::mt19937 &rng) {
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	Tuples t;
	const int n = 1 + static_cast<int>(unit(rng) * 10.0);
	double s = 4.0 * unit(rng) - 1.0;
	double p = s + unit(rng) - 0.5;
	for (int i = 0; i < n; ++i) {
		if (unit(rng) < 0.2) {
			p = std::max(p, s); // onto the diagonal when playback allows
			if (i == 0 || p > t.playback.back()) {
				s = p;
			}
		}
		if (i > 0 && !(p > t.playback.back())) {
			p = t.playback.back() + 0.01;
		}
		t.source.push_back(s);
		t.playback.push_back(p);
		s += unit(rng) < 0.25 ? 0.0 : unit(rng); // a hold, or on
		p += 0.001 + unit(rng);
	}
	return t;
}

// The source time shown at playback time p: the stretch holding p
// interpolated; slope 1 outside.
double reference_source_at(const Tuples &t, double p) {
	const std::size_t n = t.source.size();
	if (p <= t.playback.front()) {
		return t.source.front() + (p - t.playback.front());
	}
	if (p >= t.playback.back()) {
		return t.source.back() + (p - t.playback.back());
	}
	for (std::size_t j = 1; j < n; ++j) {
		if (p <= t.playback[j]) {
			const double u = (p - t.playback[j - 1]) / (t.playback[j] - t.playback[j - 1]);
			return t.source[j - 1] + (t.source[j] - t.source[j - 1]) * u;
		}
	}
	return NAN;
}

// The first playback time at which the map reaches source time s; slope 1
// outside.
double reference_playback_at(const Tuples &t, double s) {
	const std::size_t n = t.source.size();
	if (s < t.source.front()) {
		return t.playback.front() + (s - t.source.front());
	}
	if (s > t.source.back()) {
		return t.playback.back() + (s - t.source.back());
	}
	for (std::size_t j = 0; j < n; ++j) {
		if (t.source[j] == s) {
			return t.playback[j];
		}
		if (j > 0 && t.source[j - 1] < s && s < t.source[j]) {
			const double u = (s - t.source[j - 1]) / (t.source[j] - t.source[j - 1]);
			return t.playback[j - 1] + (t.playback[j] - t.playback[j - 1]) * u;
		}
	}
	return NAN;
}

// The slope of the stretch with source length that holds s (the one after s
// at a tuple, the last one at the end); 1 outside the map or without one.
double reference_rate_at(const Tuples &t, double s) {
	const std::size_t n = t.source.size();
	if (n < 2 || s < t.source.front() || s > t.source.back()) {
		return 1.0;
	}
	double rate = 1.0;
	for (std::size_t j = 1; j < n; ++j) {
		const double a = t.source[j - 1];
		const double b = t.source[j];
		if (b > a && a <= s) {
			rate = (t.playback[j] - t.playback[j - 1]) / (b - a);
			if (s < b) {
				break;
			}
		}
	}
	return rate;
}

TEST(TimeMapProperty, LookupsAgreeWithAScanOfEveryStretch) {
	std::mt19937 rng(8);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	int holds = 0;
	int diagonal = 0;
	for (int trial = 0; trial < 400; ++trial) {
		const Tuples t = random_tuples(rng);
		TimeMap m;
		ASSERT_TRUE(m.assign_finalized(t.source, t.playback).ok()) << "trial " << trial;
		const double lo = std::min(t.source.front(), t.playback.front()) - 1.0;
		const double hi = std::max(t.source.back(), t.playback.back()) + 1.0;
		std::vector<double> probes;
		for (int i = 0; i < 30; ++i) {
			probes.push_back(lo + (hi - lo) * unit(rng));
		}
		// At the tuples, and between each pair's ends.
		for (std::size_t i = 0; i < t.source.size(); ++i) {
			probes.push_back(t.source[i]);
			probes.push_back(t.playback[i]);
			if (i > 0) {
				probes.push_back(0.5 * (t.source[i - 1] + t.source[i]));
				probes.push_back(0.5 * (t.playback[i - 1] + t.playback[i]));
			}
		}
		for (const double x : probes) {
			EXPECT_NEAR(m.source_at(x), reference_source_at(t, x), 1e-12) << "trial " << trial << " source_at " << x;
			EXPECT_NEAR(m.playback_at(x), reference_playback_at(t, x), 1e-12) << "trial " << trial << " playback_at " << x;
			EXPECT_NEAR(m.rate_at(x), reference_rate_at(t, x), 1e-9) << "trial " << trial << " rate_at " << x;
			if (x >= t.source.front() && x <= t.source.back()) {
				// The forward map brings the first time s was reached back to s.
				EXPECT_NEAR(m.source_at(m.playback_at(x)), x, 1e-9) << "trial " << trial << " round trip " << x;
			}
		}
		for (std::size_t i = 0; i < t.source.size(); ++i) {
			EXPECT_EQ(m.source_at(t.playback[i]), t.source[i]) << "trial " << trial << ": a tuple's own source, exactly";
			holds += i > 0 && t.source[i] == t.source[i - 1] ? 1 : 0;
			diagonal += t.source[i] == t.playback[i] ? 1 : 0;
		}
	}
	EXPECT_GT(holds, 200);
	EXPECT_GT(diagonal, 100);
}

// playback_at and source_at from a cursor are the plain lookups bit for
// bit, whatever order the times come in: rising (a sweep, what the cursor
// is for), falling, at random, repeated, in holds, outside the map, NaN.
TEST(TimeMapProperty, LookupsFromACursorAreTheLookups) {
	std::mt19937 rng(21);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	for (int trial = 0; trial < 400; ++trial) {
		const Tuples t = random_tuples(rng);
		TimeMap m;
		ASSERT_TRUE(m.assign_finalized(t.source, t.playback).ok()) << "trial " << trial;
		const double lo = std::min(t.source.front(), t.playback.front()) - 1.0;
		const double hi = std::max(t.source.back(), t.playback.back()) + 1.0;
		std::vector<double> probes(t.source);
		probes.insert(probes.end(), t.playback.begin(), t.playback.end());
		for (int i = 0; i < 40; ++i) {
			probes.push_back(lo + (hi - lo) * unit(rng));
		}
		probes.push_back(NAN);
		for (int order = 0; order < 3; ++order) {
			if (order == 0) {
				std::sort(probes.begin(), probes.end(), [](double a, double b) { return !std::isnan(a) && (std::isnan(b) || a < b); });
			} else if (order == 1) {
				std::reverse(probes.begin(), probes.end());
			} else {
				std::shuffle(probes.begin(), probes.end(), rng);
			}
			std::size_t cursor = static_cast<std::size_t>(unit(rng) * 20.0);
			std::size_t forward = static_cast<std::size_t>(unit(rng) * 20.0);
			for (const double x : probes) {
				for (int way = 0; way < 2; ++way) {
					const double plain = way == 0 ? m.playback_at(x) : m.source_at(x);
					const double swept = way == 0 ? m.playback_at(x, &cursor) : m.source_at(x, &forward);
					if (std::isnan(plain)) {
						EXPECT_TRUE(std::isnan(swept)) << "trial " << trial;
					} else {
						EXPECT_EQ(std::memcmp(&plain, &swept, sizeof(double)), 0)
						        << "trial " << trial << " order " << order << (way == 0 ? " playback_at " : " source_at ") << x << ": "
						        << plain << " against " << swept;
					}
				}
			}
		}
	}
}

// finalize by its header: playback moved to start at the first tuple's source
// time and scaled by the acting speed, (t0, t0) before when the first tuple is
// later, (t1, t1 + dilation) after when the last is earlier.
TEST(TimeMapProperty, FinalizeAlignsScalesAndCoversTheRange) {
	std::mt19937 rng(21);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	for (int trial = 0; trial < 300; ++trial) {
		const Tuples t = random_tuples(rng);
		const double t0 = t.source.front() - (trial % 3 == 0 ? 0.0 : unit(rng));
		const double t1 = t.source.back() + (trial % 4 == 0 ? 0.0 : unit(rng));
		const double speed = trial % 2 == 0 ? 1.0 : 0.25 + 2.0 * unit(rng);
		TimeMap m;
		for (std::size_t i = 0; i < t.source.size(); ++i) {
			ASSERT_TRUE(m.add(t.source[i], t.playback[i] + 100.0).ok());
		}
		ASSERT_TRUE(m.finalize(t0, t1, speed).ok()) << "trial " << trial;
		Tuples want;
		if (t.source.front() > t0) {
			want.source.push_back(t0);
			want.playback.push_back(t0);
		}
		for (std::size_t i = 0; i < t.source.size(); ++i) {
			want.source.push_back(t.source[i]);
			want.playback.push_back(t.source.front() + (t.playback[i] - t.playback.front()) * speed);
		}
		const double dilation = want.playback.back() - want.source.back();
		if (t.source.back() < t1) {
			want.source.push_back(t1);
			want.playback.push_back(t1 + dilation);
		}
		ASSERT_EQ(m.size(), want.source.size()) << "trial " << trial;
		for (std::size_t i = 0; i < want.source.size(); ++i) {
			EXPECT_EQ(m.source()[i], want.source[i]) << "trial " << trial << " tuple " << i;
			EXPECT_NEAR(m.playback()[i], want.playback[i], 1e-12) << "trial " << trial << " tuple " << i;
		}
		EXPECT_TRUE(m.finalized());
	}
}

} // namespace
} // namespace dragimation
