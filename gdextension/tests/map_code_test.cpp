#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "core/map_code.h"
#include "core/map_pack.h"
#include "core/map_simplify.h"
#include "core/time_map.h"
#include "random_maps.h"

using namespace dragimation;
using dragimation::testing::random_map;
using dragimation::testing::same_bits;

namespace {

// The kept timing's grid (1e-5 s), in steps a second.
constexpr double kKept = 1e5;

} // namespace

TEST(MapCode, ReadsEveryTimeBackBitForBit) {
	for (unsigned seed = 1; seed <= 30; ++seed) {
		for (bool simplified : {false, true}) {
			const TimeMap m = random_map(seed, 50 * static_cast<int>(seed), simplified, kKept);
			const std::string stream = code_map(m, kKept);
			TimeMap back;
			const Status s = decode_map(stream, m.size(), kKept, &back);
			ASSERT_TRUE(s.ok()) << seed << " " << s.message;
			EXPECT_TRUE(same_bits(back.source(), m.source())) << seed;
			EXPECT_TRUE(same_bits(back.playback(), m.playback())) << seed;
		}
	}
}

TEST(MapCode, ReadsBackTimesOfEveryKind) {
	// On each grid, off them all, negative, -0, past a million seconds, the
	// largest and the smallest doubles, and holds.
	const double tiny = std::numeric_limits<double>::denorm_min();
	const std::vector<double> s{-0.0, 4.5e-9, 3.5e-8, 2.5e-7, 1.5e-6, 1e-5, 0.1 + 1e-15, 0.2, 0.2, 2e6, 2e6, 1e300};
	const std::vector<double> p{-1.0, -tiny, 0.0, tiny, 1e-9, 0.3333, 0.5, 0.75, 1.0, 3e6, 4e6, 1e301};
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized(s, p).ok());
	TimeMap back;
	const Status status = decode_map(code_map(m, kKept), m.size(), kKept, &back);
	ASSERT_TRUE(status.ok()) << status.message;
	EXPECT_TRUE(same_bits(back.source(), s));
	EXPECT_TRUE(same_bits(back.playback(), p));
}

TEST(MapCode, SmallerThanTheDeflatableStreamOfFormatFour) {
	// The varint stream of format 4 is what was deflated; the coded stream
	// must be well under that stream, a few bits a time.
	const TimeMap m = random_map(3, 4000, true, kKept);
	const std::string coded = code_map(m, kKept);
	EXPECT_LT(coded.size(), pack_map(m, kKept).size() * 3 / 4);
	EXPECT_LT(coded.size(), m.size() * 2 * 2) << "under two bytes a time";
}

TEST(MapCode, RefusesADamagedStreamAndLeavesTheMap) {
	const TimeMap m = random_map(5, 300, true, kKept);
	const std::string stream = code_map(m, kKept);
	TimeMap kept;
	ASSERT_TRUE(kept.assign_finalized({0.0, 1.0}, {0.0, 2.0}).ok());
	std::string flipped = stream;
	flipped[stream.size() / 2] = static_cast<char>(flipped[stream.size() / 2] ^ 0x10);
	const std::string cases[] = {
	        stream.substr(0, stream.size() - 1),
	        stream + std::string(1, '\0'),
	        std::string(1, '\x01') + stream.substr(1),
	        std::string(stream.size(), '\xff'),
	        std::string(3, '\0'),
	        flipped,
	};
	for (const std::string &bad : cases) {
		TimeMap out = kept;
		const Status s = decode_map(bad, m.size(), kKept, &out);
		EXPECT_EQ(s.code, Code::invalid_data) << bad.size();
		EXPECT_EQ(out.source(), kept.source());
	}
	TimeMap out = kept;
	EXPECT_EQ(decode_map(stream, m.size() + 1, kKept, &out).code, Code::invalid_data) << "a count too high";
	EXPECT_EQ(decode_map(stream, m.size() - 1, kKept, &out).code, Code::invalid_data) << "a count too low";
	EXPECT_EQ(decode_map(stream, 0, kKept, &out).code, Code::invalid_data);
	EXPECT_EQ(decode_map(stream, 1000000000, kKept, &out).code, Code::invalid_data) << "more tuples than it can hold";
	EXPECT_EQ(out.source(), kept.source());
}

// Found by a reader of the change: a stream of zero bytes codes each time
// in a twentieth of a bit, so a hostile count took a gigabyte to refuse.
TEST(MapCode, RefusesAHostileCountWithoutDecodingItAll) {
	TimeMap kept;
	ASSERT_TRUE(kept.assign_finalized({0.0, 1.0}, {0.0, 2.0}).ok());
	const std::string zeros(10000, '\0');
	TimeMap out = kept;
	EXPECT_EQ(decode_map(zeros, 128 * zeros.size() - 1, kKept, &out).code, Code::invalid_data);
	EXPECT_EQ(decode_map(std::string(200000, '\0'), (std::size_t{1} << 24) + 1, kKept, &out).code, Code::invalid_data)
	        << "more tuples than a kept timing holds";
	EXPECT_EQ(out.source(), kept.source());
}

TEST(MapCode, RefusesTimesThatAreNoFinalizedMap) {
	const double inf = std::numeric_limits<double>::infinity();
	const std::vector<std::vector<double>> cases[] = {
	        {{0.0, 2.0, 1.0, 3.0}, {0.0, 1.0, 2.0, 3.0}},
	        {{0.0, 1.0, 2.0, 3.0}, {0.0, 1.0, 1.0, 3.0}},
	        {{0.0, inf}, {0.0, 1.0}},
	        {{0.0, 1.0}, {0.0, std::nan("")}},
	};
	for (const auto &c : cases) {
		TimeMap out;
		ASSERT_TRUE(out.assign_finalized({0.0, 1.0}, {0.0, 2.0}).ok());
		const Status s = decode_map(code_times(c[0], c[1], kKept), c[0].size(), kKept, &out);
		EXPECT_EQ(s.code, Code::invalid_data);
		EXPECT_EQ(out.playback(), (std::vector<double>{0.0, 2.0}));
	}
}
