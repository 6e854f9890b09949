// An identity map is an identity, and a push is local: properties of
// retime_keys over clips up to an hour long at 240 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "core/key_retimer.h"
#include "core/time_map.h"

namespace dragimation {
namespace {

// What DragimationRetimer asks for (animation_retimer.gd).
RetimeOptions godot_options() {
	RetimeOptions o;
	o.min_separation = 1e-4;
	o.relative_separation = 1.05e-5;
	return o;
}

TimeMap identity(double length) {
	TimeMap m;
	EXPECT_TRUE(m.add(0.0, 0.0).ok());
	EXPECT_TRUE(m.add(length, length).ok());
	EXPECT_TRUE(m.finalize(0.0, length, 1.0).ok());
	return m;
}

// Keys at i / rate, as an editor or an importer writes them.
std::vector<double> clip(double seconds, double rate) {
	const std::size_t n = static_cast<std::size_t>(std::llround(seconds * rate)) + 1;
	std::vector<double> keys(n);
	for (std::size_t i = 0; i < n; ++i) {
		keys[i] = static_cast<double>(i) / rate;
	}
	return keys;
}

bool bit_identical(const std::vector<double> &a, const std::vector<double> &b) {
	return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

TEST(KeyRetimerIdentity, TenMinutesAt120HzStayBitForBit) {
	// Before: keys drifted from 278 s on and the last moved from 600 s to 886 s.
	const std::vector<double> keys = clip(600.0, 120.0);
	ASSERT_EQ(keys.size(), 72001u);
	std::vector<double> out;
	ASSERT_TRUE(retime_keys(identity(600.0), keys, godot_options(), &out).ok());
	EXPECT_TRUE(bit_identical(out, keys));
	EXPECT_EQ(out.back(), 600.0);
}

TEST(KeyRetimerIdentity, TenMillionKeysOneMillisecondApartStayBitForBit) {
	// Before: the last key went to 2.4e134 s.
	std::vector<double> keys(10000000);
	for (std::size_t i = 0; i < keys.size(); ++i) {
		keys[i] = static_cast<double>(i) * 1e-3;
	}
	std::vector<double> out;
	ASSERT_TRUE(retime_keys(identity(keys.back()), keys, RetimeOptions{}, &out).ok());
	EXPECT_TRUE(bit_identical(out, keys));
}

TEST(KeyRetimerIdentity, KeysCloserThanTheMinimumKeepTheirGap) {
	// 20 us apart: closer than min_separation, yet an identity moves none.
	const std::vector<double> keys{0.0, 2e-5, 4e-5, 0.5, 0.50002};
	std::vector<double> out;
	ASSERT_TRUE(retime_keys(identity(1.0), keys, godot_options(), &out).ok());
	EXPECT_TRUE(bit_identical(out, keys));
}

// Keys exactly the wanted gap apart are not closer than it: an identity
// leaves them bit for bit, also where the key before plus their difference
// rounds to another double than the key.
TEST(KeyRetimerIdentity, KeysExactlyTheGapApartStayBitForBit) {
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> early(0.0, 0.5);
	std::uniform_real_distribution<double> late(1.0, 2.0);
	int rounded = 0;
	for (int trial = 0; trial < 2000; ++trial) {
		const std::vector<double> keys{early(rng), late(rng)};
		RetimeOptions options;
		options.min_separation = keys[1] - keys[0];
		rounded += keys[0] + options.min_separation != keys[1] ? 1 : 0;
		std::vector<double> out;
		ASSERT_TRUE(retime_keys(identity(2.0), keys, options, &out).ok());
		ASSERT_TRUE(bit_identical(out, keys)) << "keys " << keys[0] << ", " << keys[1];
	}
	EXPECT_GT(rounded, 20) << "the case that rounds was tried";
}

// Property: random clips up to an hour at up to 240 Hz, with random start
// offsets and rates, are left bit for bit by an identity map (made by
// finalize and read from a file alike).
TEST(KeyRetimerIdentity, RandomClipsUpToAnHourAt240Hz) {
	std::mt19937 rng(20121);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	const double rates[] = {24.0, 30.0, 60.0, 120.0, 240.0};
	for (int trial = 0; trial < 24; ++trial) {
		const double seconds = trial == 0 ? 3600.0 : 1.0 + unit(rng) * 3599.0;
		const double rate = trial == 0 ? 240.0 : rates[trial % 5];
		std::vector<double> keys = clip(seconds, rate);
		const double offset = unit(rng) * 0.01;
		for (double &k : keys) {
			k += offset;
		}
		const double length = keys.back() + unit(rng);
		TimeMap from_file;
		ASSERT_TRUE(from_file.assign_finalized({0.0, length}, {0.0, length}).ok());
		for (const TimeMap *map : {&from_file}) {
			std::vector<double> out;
			ASSERT_TRUE(retime_keys(*map, keys, RetimeOptions{}, &out).ok());
			EXPECT_TRUE(bit_identical(out, keys)) << seconds << " s at " << rate << " Hz";
		}
		std::vector<double> out;
		ASSERT_TRUE(retime_keys(identity(length), keys, RetimeOptions{}, &out).ok());
		EXPECT_TRUE(bit_identical(out, keys)) << seconds << " s at " << rate << " Hz, finalized";
		// Godot can hold these keys only while they are further apart than
		// 1e-5 of their time; then its options leave them bit for bit too.
		if (1.0 / rate > 1.05e-5 * length) {
			ASSERT_TRUE(retime_keys(identity(length), keys, godot_options(), &out).ok());
			EXPECT_TRUE(bit_identical(out, keys)) << seconds << " s at " << rate << " Hz, Godot's separation";
		}
	}
}

// Property: under a random smooth map that keeps keys further apart than the
// minimum separation, every key lands exactly where the map puts it.
TEST(KeyRetimerIdentity, NoCollisionMeansNoPush) {
	std::mt19937 rng(7);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	for (int trial = 0; trial < 40; ++trial) {
		const double seconds = 1.0 + unit(rng) * 600.0;
		const std::vector<double> keys = clip(seconds, 120.0);
		TimeMap m;
		double p = 0.0;
		const int tuples = 2 + static_cast<int>(unit(rng) * 300);
		for (int i = 0; i < tuples; ++i) {
			ASSERT_TRUE(m.add(i + 1 == tuples ? seconds : seconds * i / (tuples - 1), p).ok());
			p += (0.3 + 3.0 * unit(rng)) * seconds / (tuples - 1); // 0.3x to 3.3x speed
		}
		ASSERT_TRUE(m.finalize(0.0, seconds, 1.0).ok());
		std::vector<double> out;
		ASSERT_TRUE(retime_keys(m, keys, RetimeOptions{}, &out).ok());
		ASSERT_EQ(out.size(), keys.size());
		for (std::size_t i = 0; i < keys.size(); ++i) {
			ASSERT_EQ(out[i], m.playback_at(keys[i])) << "trial " << trial << " key " << i;
		}
	}
}

// A jump over a stretch squeezes its keys together: only they are pushed,
// each by at most the gap per squeezed key before it, and the keys after
// the squeeze land exactly where the map puts them again.
TEST(KeyRetimerIdentity, APushStaysLocal) {
	TimeMap m;
	// Source 1..2 s passes in 1 us of playback; elsewhere slope 1.
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0, 2.0, 3600.0}, {0.0, 1.0, 1.000001, 3599.000001}).ok());
	const std::vector<double> keys = clip(3600.0, 24.0);
	std::vector<double> out;
	const RetimeOptions o = godot_options();
	ASSERT_TRUE(retime_keys(m, keys, o, &out).ok());
	std::size_t pushed_run = 0;
	std::size_t pushed_total = 0;
	for (std::size_t i = 0; i < keys.size(); ++i) {
		const double t = m.playback_at(keys[i]);
		if (out[i] == t) {
			pushed_run = 0;
			continue;
		}
		++pushed_run;
		++pushed_total;
		ASSERT_GT(i, 0u);
		EXPECT_GT(out[i], t) << "a push goes forward only";
		EXPECT_LE(out[i] - t, static_cast<double>(pushed_run) * o.min_separation + 1e-12) << "key " << i;
		EXPECT_GE(out[i] - out[i - 1], o.min_separation - 1e-15);
	}
	EXPECT_EQ(pushed_total, 24u) << "the 24 keys in (1 s, 2 s] land within 1 us after the key at 1 s";
	EXPECT_EQ(out.back(), m.playback_at(3600.0));
}

TEST(KeyRetimerIdentity, HostSeparationIsNeverWaived) {
	// Keys 20 us apart shifted to 100 s: Godot merges keys within 1e-3 s
	// there, so the gap the keys had is not enough.
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0}, {100.0, 101.0}).ok());
	std::vector<double> out;
	const RetimeOptions o = godot_options();
	ASSERT_TRUE(retime_keys(m, {0.5, 0.50002}, o, &out).ok());
	EXPECT_EQ(out[0], 100.5);
	// Godot merges a key inserted within 1e-5 * t of the key before it.
	EXPECT_GE(out[1] - out[0], o.relative_separation * out[0]);
	EXPECT_LE(out[1] - out[0], o.relative_separation * out[1]);
}

} // namespace
} // namespace dragimation
