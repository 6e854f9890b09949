#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "core/monotone_fit.h"

namespace dragimation {
namespace {

std::vector<double> fit(const std::vector<double> &values, const std::vector<double> &at) {
	std::vector<double> out;
	EXPECT_TRUE(fit_non_decreasing(values, at, &out).ok());
	return out;
}

std::vector<double> steps(std::size_t n, double dt) {
	std::vector<double> at;
	for (std::size_t i = 0; i < n; ++i) {
		at.push_back(static_cast<double>(i) * dt);
	}
	return at;
}

// The least-squares non-decreasing fit by its closed form: at i, the
// largest over j <= i of the smallest over k >= i of mean(values[j..k]).
std::vector<double> brute_isotonic(const std::vector<double> &values) {
	const std::size_t n = values.size();
	std::vector<double> out(n);
	for (std::size_t i = 0; i < n; ++i) {
		double best = -std::numeric_limits<double>::infinity();
		for (std::size_t j = 0; j <= i; ++j) {
			double lowest = std::numeric_limits<double>::infinity();
			for (std::size_t k = i; k < n; ++k) {
				double total = 0.0;
				for (std::size_t m = j; m <= k; ++m) {
					total += values[m];
				}
				lowest = std::min(lowest, total / static_cast<double>(k - j + 1));
			}
			best = std::max(best, lowest);
		}
		out[i] = best;
	}
	return out;
}

TEST(MonotoneFit, ANonDecreasingSequenceComesBackAsItIs) {
	const std::vector<double> values = {0.0, 0.1, 0.1, 0.4, 0.9};
	EXPECT_EQ(fit(values, steps(values.size(), 0.01)), values);
}

TEST(MonotoneFit, AStepBackIsPooledAndRunsBetweenTheNeighbours) {
	// 0, 1, then 3 and 1 pooled to 2 around t = 2.5, then 4: the pooled pair
	// runs on the line from (1, 1) to (2.5, 2) and from there to (4, 4).
	const std::vector<double> out = fit({0.0, 1.0, 3.0, 1.0, 4.0}, {0.0, 1.0, 2.0, 3.0, 4.0});
	ASSERT_EQ(out.size(), 5u);
	EXPECT_DOUBLE_EQ(out[0], 0.0);
	EXPECT_DOUBLE_EQ(out[1], 1.0);
	EXPECT_NEAR(out[2], 1.0 + (2.0 - 1.0) * (2.0 - 1.0) / 1.5, 1e-12);
	EXPECT_NEAR(out[3], 2.0 + (4.0 - 2.0) * (3.0 - 2.5) / 1.5, 1e-12);
	EXPECT_DOUBLE_EQ(out[4], 4.0);
}

TEST(MonotoneFit, ABlockAtAnEndStandsAtItsMean) {
	const std::vector<double> out = fit({2.0, 1.0, 3.0}, {0.0, 1.0, 2.0});
	ASSERT_EQ(out.size(), 3u);
	// The first block (mean 1.5, centre 0.5) has no block before it.
	EXPECT_DOUBLE_EQ(out[0], 1.5);
	EXPECT_NEAR(out[1], 1.5 + 1.5 * (1.0 - 0.5) / 1.5, 1e-12);
	EXPECT_DOUBLE_EQ(out[2], 3.0);
}

// Property, against the brute-force reference: on random sequences the fit
// never goes back, equals the least-squares fit wherever that fit pools
// nothing, and inside a pooled block lies between the least-squares fit's
// levels before and after the block.
TEST(MonotoneFit, RandomSequencesAgreeWithTheLeastSquaresFit) {
	std::mt19937 rng(11);
	std::uniform_real_distribution<double> noise(-1.0, 1.0);
	std::uniform_int_distribution<int> length(1, 24);
	for (int run = 0; run < 400; ++run) {
		const std::size_t n = static_cast<std::size_t>(length(rng));
		std::vector<double> values;
		for (std::size_t i = 0; i < n; ++i) {
			values.push_back(0.1 * static_cast<double>(i) + noise(rng));
		}
		const std::vector<double> at = steps(n, 0.008);
		const std::vector<double> out = fit(values, at);
		const std::vector<double> reference = brute_isotonic(values);
		ASSERT_EQ(out.size(), n);
		for (std::size_t i = 0; i < n; ++i) {
			if (i > 0) {
				EXPECT_GE(out[i], out[i - 1] - 1e-12) << "run " << run << " event " << i;
			}
			const bool alone =
			        (i == 0 || reference[i - 1] < reference[i] - 1e-12) && (i + 1 == n || reference[i] < reference[i + 1] - 1e-12);
			if (alone) {
				EXPECT_NEAR(out[i], reference[i], 1e-9) << "run " << run << " event " << i;
			}
			// The levels of the blocks before and after this one.
			double before = reference[i];
			for (std::size_t j = i; j-- > 0;) {
				if (reference[j] < reference[i] - 1e-12) {
					before = reference[j];
					break;
				}
			}
			double after = reference[i];
			for (std::size_t j = i + 1; j < n; ++j) {
				if (reference[j] > reference[i] + 1e-12) {
					after = reference[j];
					break;
				}
			}
			EXPECT_GE(out[i], before - 1e-9) << "run " << run << " event " << i;
			EXPECT_LE(out[i], after + 1e-9) << "run " << run << " event " << i;
		}
	}
}

TEST(MonotoneFit, AShakyRampIsFollowedCloserThanByFlatBlocks) {
	std::mt19937 rng(5);
	std::normal_distribution<double> noise(0.0, 0.05);
	std::vector<double> values;
	const std::vector<double> at = steps(2000, 0.001);
	for (double t : at) {
		values.push_back(t + noise(rng));
	}
	const std::vector<double> out = fit(values, at);
	const std::vector<double> flat = brute_isotonic(std::vector<double>(values.begin(), values.begin() + 200));
	double squares = 0.0;
	double flat_squares = 0.0;
	for (std::size_t i = 0; i < 200; ++i) {
		squares += (out[i] - at[i]) * (out[i] - at[i]);
		flat_squares += (flat[i] - at[i]) * (flat[i] - at[i]);
	}
	EXPECT_LT(squares, flat_squares);
	double all = 0.0;
	for (std::size_t i = 0; i < at.size(); ++i) {
		all += (out[i] - at[i]) * (out[i] - at[i]) / static_cast<double>(at.size());
	}
	EXPECT_LT(std::sqrt(all), 0.01);
}

TEST(MonotoneFit, RefusesListsOfDifferentSizesAndNonFiniteNumbers) {
	std::vector<double> out = {1.0};
	EXPECT_EQ(fit_non_decreasing({1.0, 2.0}, {0.0}, &out).code, Code::invalid_argument);
	EXPECT_TRUE(out.empty());
	EXPECT_EQ(fit_non_decreasing({1.0, std::nan("")}, {0.0, 1.0}, &out).code, Code::not_finite);
	EXPECT_EQ(fit_non_decreasing({1.0, 2.0}, {0.0, std::numeric_limits<double>::infinity()}, &out).code, Code::not_finite);
	EXPECT_TRUE(fit_non_decreasing({}, {}, &out).ok());
	EXPECT_TRUE(out.empty());
}

} // namespace
} // namespace dragimation
