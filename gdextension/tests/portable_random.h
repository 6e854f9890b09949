// Random input every platform draws alike. The standard fixes what
// std::mt19937_64 returns but not what its distributions make of it:
// libstdc++ and libc++ (the cross builds' runtime) turn the same stream into
// different numbers, so a test drawing through them meets other cases on
// each platform. These draws use only the generator's raw bits and IEEE
// arithmetic (no libm call, whose last bit may differ between C libraries).
#pragma once

#include <cstdint>
#include <random>

namespace dragimation::testing {

class PortableRandom {
public:
	explicit PortableRandom(std::uint64_t seed) : engine_(seed) {}

	// A double in [0, 1) from the top 53 bits of one draw.
	double unit() { return static_cast<double>(engine_() >> 11) * (1.0 / 9007199254740992.0); }

	// A double in [lo, hi).
	double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }

	// An integer in [lo, hi], each equally likely (the draw's remainder bias
	// is below 2^-60 for the small ranges tests ask for).
	int integer(int lo, int hi) {
		const std::uint64_t span = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo + 1);
		return lo + static_cast<int>(engine_() % span);
	}

	// Near-normal noise of the given standard deviation: the sum of twelve
	// uniform draws less six has mean 0 and variance 1 (Irwin-Hall), with
	// tails cut at six deviations, which a shaking hand does not miss.
	double normal(double sigma) {
		double sum = 0.0;
		for (int i = 0; i < 12; ++i) {
			sum += unit();
		}
		return sigma * (sum - 6.0);
	}

private:
	std::mt19937_64 engine_;
};

} // namespace dragimation::testing
