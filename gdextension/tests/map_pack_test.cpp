#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "core/map_pack.h"
#include "core/map_simplify.h"
#include "core/time_map.h"
#include "random_maps.h"

using namespace dragimation;
using dragimation::testing::random_map;
using dragimation::testing::same_bits;

namespace {

// The kept timing's grid (1e-5 s) and format 3's (1e-7 s), in steps a second.
constexpr double kKept = 1e5;
constexpr double kFormat3 = 1e7;

} // namespace

TEST(MapPack, ReadsEveryTimeBackBitForBit) {
	for (unsigned seed = 1; seed <= 20; ++seed) {
		for (bool simplified : {false, true}) {
			for (double steps : {kKept, kFormat3}) {
				const TimeMap m = random_map(seed, 500, simplified, steps);
				const std::string stream = pack_map(m, steps);
				TimeMap back;
				ASSERT_TRUE(unpack_map(stream, m.size(), steps, &back).ok()) << seed;
				EXPECT_TRUE(same_bits(back.source(), m.source())) << seed;
				EXPECT_TRUE(same_bits(back.playback(), m.playback())) << seed;
			}
			const TimeMap m = random_map(seed, 500, simplified, kKept);
			const std::string stream = pack_map(m, kKept);
			TimeMap back;
			ASSERT_TRUE(unpack_map(pack_map(m, kFormat3), m.size(), kFormat3, &back).ok()) << seed;
			EXPECT_TRUE(same_bits(back.source(), m.source())) << seed;
			EXPECT_TRUE(same_bits(back.playback(), m.playback())) << seed;
			std::string text;
			ASSERT_TRUE(from_base64(to_base64(stream), &text));
			EXPECT_EQ(text, stream) << "base64 round trip";
		}
	}
}

TEST(MapPack, TimesOnTheGridTakeFewBytes) {
	const TimeMap m = random_map(3, 2000, true, kKept);
	const std::string stream = pack_map(m, kKept);
	EXPECT_LT(stream.size(), m.size() * 2 * 4) << "a few bytes a time, not 8";
	// The same times on format 3's finer grid take more.
	EXPECT_LT(stream.size(), pack_map(m, kFormat3).size());
}

TEST(MapPack, RefusesADamagedStreamAndLeavesTheMap) {
	const TimeMap m = random_map(5, 100, true, kKept);
	const std::string stream = pack_map(m, kKept);
	TimeMap kept;
	ASSERT_TRUE(kept.assign_finalized({0.0, 1.0}, {0.0, 2.0}).ok());
	const std::string cases[] = {
	        stream.substr(0, stream.size() - 1),
	        stream + std::string(1, '\0'),
	        std::string(1, '\x0b') + stream.substr(1),
	        std::string(stream.size(), '\xff'),
	};
	for (const std::string &bad : cases) {
		TimeMap out = kept;
		const Status s = unpack_map(bad, m.size(), kKept, &out);
		EXPECT_EQ(s.code, Code::invalid_data);
		EXPECT_EQ(out.source(), kept.source());
	}
	TimeMap out = kept;
	EXPECT_EQ(unpack_map(stream, m.size() + 1, kKept, &out).code, Code::invalid_data) << "a count too high";
	EXPECT_EQ(unpack_map(stream, m.size() - 1, kKept, &out).code, Code::invalid_data) << "a count too low";
	EXPECT_EQ(unpack_map(stream, 0, kKept, &out).code, Code::invalid_data);
	// Playback that does not increase is no finalized map.
	TimeMap flat;
	std::string raw;
	for (double t : {0.0, 1.0, 0.0, 0.0}) {
		raw.push_back('\x03');
		char bytes[8];
		std::memcpy(bytes, &t, 8);
		raw.append(bytes, 8);
	}
	EXPECT_EQ(unpack_map(raw, 2, kKept, &flat).code, Code::invalid_data);
	std::string text;
	for (const char *not_base64 : {"abc", "ab!d", "a===", "AB=C", "AB=="}) {
		EXPECT_FALSE(from_base64(not_base64, &text)) << not_base64;
	}
	EXPECT_TRUE(from_base64("AA==", &text));
}
