// The trend filter against an exact solve written here. For a handful of
// values the l1 trend objective's minimum is found by brute force over
// which changes of slope are zero and the signs of the others (each such
// pattern is a small equality-constrained least-squares problem, solved
// directly): one of them holds the optimum, so the lowest objective among
// them is the true minimum. The filter (an iterative solver) must come out
// within its stated tolerance of it; trend_times must filter each stretch
// between rests so, with the lambda its header gives.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <utility>
#include <vector>

#include "core/path_fit_trend.h"

namespace dragimation {
namespace {

// Row k of D: the change of slope at value k + 1.
std::vector<double> slope_change_row(const std::vector<double> &t, std::size_t k) {
	std::vector<double> row(t.size(), 0.0);
	const double g0 = t[k + 1] - t[k];
	const double g1 = t[k + 2] - t[k + 1];
	row[k] = 1.0 / g0;
	row[k + 1] = -1.0 / g0 - 1.0 / g1;
	row[k + 2] = 1.0 / g1;
	return row;
}

double row_dot(const std::vector<double> &row, const std::vector<double> &x) {
	double sum = 0.0;
	for (std::size_t i = 0; i < x.size(); ++i) {
		sum += row[i] * x[i];
	}
	return sum;
}

// The l1 trend objective of the header, D's rows given.
double objective(const std::vector<std::vector<double>> &rows, const std::vector<double> &y, double lambda, const std::vector<double> &x) {
	double f = 0.0;
	for (std::size_t i = 0; i < y.size(); ++i) {
		f += 0.5 * (y[i] - x[i]) * (y[i] - x[i]);
	}
	for (const std::vector<double> &row : rows) {
		f += lambda * std::abs(row_dot(row, x));
	}
	return f;
}

// Solves a x = b (square, small) by Gaussian elimination with pivoting;
// false when singular.
bool solve(std::vector<std::vector<double>> a, std::vector<double> b, std::vector<double> *x) {
	const std::size_t n = b.size();
	for (std::size_t c = 0; c < n; ++c) {
		std::size_t pivot = c;
		for (std::size_t r = c + 1; r < n; ++r) {
			if (std::abs(a[r][c]) > std::abs(a[pivot][c])) {
				pivot = r;
			}
		}
		if (!(std::abs(a[pivot][c]) > 1e-300)) {
			return false;
		}
		std::swap(a[c], a[pivot]);
		std::swap(b[c], b[pivot]);
		for (std::size_t r = c + 1; r < n; ++r) {
			const double f = a[r][c] / a[c][c];
			for (std::size_t k = c; k < n; ++k) {
				a[r][k] -= f * a[c][k];
			}
			b[r] -= f * b[c];
		}
	}
	x->assign(n, 0.0);
	for (std::size_t c = n; c-- > 0;) {
		double v = b[c];
		for (std::size_t k = c + 1; k < n; ++k) {
			v -= a[c][k] * (*x)[k];
		}
		(*x)[c] = v / a[c][c];
	}
	return true;
}

// The exact minimiser, by every pattern of zero, rising and falling changes
// of slope (3^(m-2) of them: small m only).
std::vector<double> exact_trend(const std::vector<double> &t, const std::vector<double> &y, double lambda) {
	const std::size_t m = y.size();
	const std::size_t kinks = m - 2;
	std::vector<std::vector<double>> rows;
	for (std::size_t k = 0; k < kinks; ++k) {
		rows.push_back(slope_change_row(t, k));
	}
	std::size_t patterns = 1;
	for (std::size_t k = 0; k < kinks; ++k) {
		patterns *= 3;
	}
	std::vector<double> best = y;
	double best_f = objective(rows, y, lambda, y);
	for (std::size_t code = 0; code < patterns; ++code) {
		// x = y - lambda D_S^T s - D_A^T mu, with D_A x = 0.
		std::vector<double> base = y;
		std::vector<std::size_t> zero;
		std::size_t c = code;
		for (std::size_t k = 0; k < kinks; ++k, c /= 3) {
			const int kind = static_cast<int>(c % 3); // 0: zero, 1: rising, 2: falling
			if (kind == 0) {
				zero.push_back(k);
				continue;
			}
			const double s = kind == 1 ? 1.0 : -1.0;
			for (std::size_t i = 0; i < m; ++i) {
				base[i] -= lambda * s * rows[k][i];
			}
		}
		std::vector<double> x = base;
		if (!zero.empty()) {
			std::vector<std::vector<double>> gram(zero.size(), std::vector<double>(zero.size(), 0.0));
			std::vector<double> rhs(zero.size());
			for (std::size_t a = 0; a < zero.size(); ++a) {
				for (std::size_t b = 0; b < zero.size(); ++b) {
					gram[a][b] = row_dot(rows[zero[a]], rows[zero[b]]);
				}
				rhs[a] = row_dot(rows[zero[a]], base);
			}
			std::vector<double> mu;
			if (!solve(gram, rhs, &mu)) {
				continue;
			}
			for (std::size_t a = 0; a < zero.size(); ++a) {
				for (std::size_t i = 0; i < m; ++i) {
					x[i] -= mu[a] * rows[zero[a]][i];
				}
			}
		}
		const double f = objective(rows, y, lambda, x);
		if (f < best_f) {
			best_f = f;
			best = x;
		}
	}
	return best;
}

// Random values of a pace that changes now and then, with noise, at
// uneven times.
void random_series(std::mt19937 &rng, std::size_t m, std::vector<double> *t, std::vector<double> *y) {
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	std::normal_distribution<double> noise(0.0, 0.02);
	t->clear();
	y->clear();
	double time = unit(rng);
	double value = unit(rng);
	double slope = 2.0 * unit(rng);
	for (std::size_t i = 0; i < m; ++i) {
		t->push_back(time);
		y->push_back(value + noise(rng));
		const double gap = (0.5 + unit(rng)) / 120.0;
		time += gap;
		if (unit(rng) < 0.25) {
			slope = 2.0 * unit(rng);
		}
		value += slope * gap;
	}
}

// The solver stops on its residuals (1e-4 per value), which leaves its
// result up to 7e-4 s of source time from the exact optimum on these inputs
// (measured at 8 values; 2e-4 at 5): a few hundredths of a frame.
constexpr double kSolverSlack = 2e-3;

TEST(PathFitTrendProperty, ReachesTheExactOptimumOnSmallInputs) {
	std::mt19937 rng(9);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	int sparse = 0;
	int moved = 0;
	for (int trial = 0; trial < 60; ++trial) {
		const std::size_t m = 4 + trial % 5;
		std::vector<double> t;
		std::vector<double> y;
		random_series(rng, m, &t, &y);
		const double lambda = std::pow(10.0, -5.0 + 3.0 * unit(rng));
		const std::vector<double> x = trend_filter(t, y, lambda);
		const std::vector<double> best = exact_trend(t, y, lambda);
		ASSERT_EQ(x.size(), m);
		for (std::size_t i = 0; i < m; ++i) {
			EXPECT_NEAR(x[i], best[i], kSolverSlack) << "trial " << trial << " value " << i << ", lambda " << lambda;
		}
		// The optimum is not the data itself: lambda bites.
		int zeros = 0;
		double change = 0.0;
		for (std::size_t k = 0; k + 2 < m; ++k) {
			zeros += std::abs(row_dot(slope_change_row(t, k), best)) < 1e-9 ? 1 : 0;
		}
		for (std::size_t i = 0; i < m; ++i) {
			change = std::max(change, std::abs(best[i] - y[i]));
		}
		sparse += zeros > 0 ? 1 : 0;
		moved += change > 4.0 * kSolverSlack ? 1 : 0;
	}
	EXPECT_GT(sparse, 30) << "most optima have changes of slope that are exactly zero";
	EXPECT_GT(moved, 30) << "most optima are well away from the data";
}

// A straight path at 100 px per second of source time.
MotionPath line() {
	std::vector<double> times;
	std::vector<Vec3> points;
	for (int i = 0; i <= 200; ++i) {
		times.push_back(i / 100.0);
		points.push_back({static_cast<double>(i), 0.0, 0.0});
	}
	MotionPath path;
	EXPECT_TRUE(path.build(times, points, 1.0, 0.0).ok());
	return path;
}

// trend_times by its header: lambda = stiffness x (variance - kSteadyVariance)
// / speed^2; the press and the last event as they were; each stretch between
// rests (an interval over 2.5 usual ones) filtered on its own; within the
// path's times.
TEST(PathFitTrendProperty, TimesFilterEachStretchBetweenRestsOnItsOwn) {
	const MotionPath path = line();
	std::mt19937 rng(17);
	std::normal_distribution<double> shake(0.0, 1.5);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	// Intervals in usual ones: 2 is no rest, 3 and 6 are.
	for (const double rest : {2.0, 3.0, 6.0}) {
		std::vector<double> times{0.0};
		std::vector<double> arcs{5.0};
		std::vector<std::size_t> starts{1};
		double now = 0.0;
		double arc = 5.0;
		for (int i = 1; i <= 10; ++i) {
			const double gap = (i == 5 ? rest : (0.95 + 0.1 * unit(rng))) / 120.0;
			if (i == 5 && rest > 2.5) {
				starts.push_back(times.size());
			}
			now += gap;
			arc += (i < 5 ? 20.0 : 180.0) * gap;
			times.push_back(now);
			arcs.push_back(std::clamp(arc + shake(rng), 0.0, path.length()));
		}
		const double stiffness = 2.0;
		const double variance = 4.0;
		const std::vector<double> out = trend_times(path, times, arcs, stiffness, variance);
		ASSERT_EQ(out.size(), arcs.size());
		const double lambda = stiffness * (variance - kSteadyVariance) / (100.0 * 100.0);
		std::vector<double> expected(arcs.size());
		for (std::size_t i = 0; i < arcs.size(); ++i) {
			expected[i] = path.time_at(arcs[i]);
		}
		starts.push_back(arcs.size() - 1);
		// The same by the filter itself, stretch by stretch: what the
		// trend_filter test above checks, composed as the header says.
		std::vector<double> composed = expected;
		for (std::size_t s = 0; s + 1 < starts.size(); ++s) {
			const std::size_t a = starts[s];
			const std::size_t b = starts[s + 1];
			const std::vector<double> x =
			        trend_filter({times.begin() + a, times.begin() + b}, {expected.begin() + a, expected.begin() + b}, lambda);
			for (std::size_t k = 0; k < x.size(); ++k) {
				composed[a + k] = std::clamp(x[k], path.start_time(), path.end_time());
			}
		}
		for (std::size_t s = 0; s + 1 < starts.size(); ++s) {
			const std::size_t a = starts[s];
			const std::size_t b = starts[s + 1];
			if (b - a < 4) {
				continue;
			}
			const std::vector<double> x =
			        exact_trend({times.begin() + a, times.begin() + b}, {expected.begin() + a, expected.begin() + b}, lambda);
			for (std::size_t k = 0; k < x.size(); ++k) {
				expected[a + k] = std::clamp(x[k], path.start_time(), path.end_time());
			}
		}
		for (std::size_t i = 0; i < out.size(); ++i) {
			EXPECT_NEAR(out[i], expected[i], kSolverSlack) << "rest of " << rest << " intervals, event " << i;
			EXPECT_NEAR(out[i], composed[i], 1e-12) << "rest of " << rest << " intervals, event " << i;
		}
		EXPECT_EQ(out.front(), path.time_at(arcs.front()));
		EXPECT_EQ(out.back(), path.time_at(arcs.back()));
	}
}

// The jitter's variance, by its header: the median of the cursors' squared
// second differences over 6 v per axis times the median of a chi-square of
// two degrees (2 ln 2). Odd counts of differences: one median.
TEST(PathFitTrendProperty, JitterVarianceIsTheMedianSecondDifference) {
	std::mt19937 rng(4);
	std::uniform_real_distribution<double> unit(-5.0, 5.0);
	for (int trial = 0; trial < 200; ++trial) {
		const std::size_t n = 3 + 2 * static_cast<std::size_t>(trial % 4);
		std::vector<Vec3> cursors;
		for (std::size_t i = 0; i < n; ++i) {
			cursors.push_back({10.0 * static_cast<double>(i) + unit(rng), unit(rng), 0.0});
		}
		std::vector<double> squares;
		for (std::size_t i = 1; i + 1 < n; ++i) {
			const Vec3 d = cursors[i + 1] - cursors[i] * 2.0 + cursors[i - 1];
			squares.push_back(dot(d, d));
		}
		std::sort(squares.begin(), squares.end());
		const double want = squares[squares.size() / 2] / (12.0 * std::log(2.0));
		EXPECT_NEAR(jitter_variance(cursors), want, 1e-12 * (1.0 + want)) << "trial " << trial << ", " << n << " cursors";
	}
}

// Where the path's speed changes from one sample to the next, the speed that
// scales lambda is the one over kSpeedSamples (3) samples either side of each
// event's sample (as many as there are near the path's ends), the median
// over the events (the press left out).
TEST(PathFitTrendProperty, LambdaScalesWithThePathsSpeedAroundTheEvents) {
	std::vector<double> times{0.0};
	std::vector<Vec3> points{{0.0, 0.0, 0.0}};
	for (int i = 1; i <= 120; ++i) {
		// A pixel a sample, in 10 ms and 40 ms by turns.
		times.push_back(times.back() + (i % 2 == 0 ? 0.01 : 0.04) * (i > 60 ? 3.0 : 1.0));
		points.push_back({static_cast<double>(i), 0.0, 0.0});
	}
	MotionPath path;
	ASSERT_TRUE(path.build(times, points, 1.0, 0.0).ok());
	ASSERT_EQ(path.size(), 121u);
	std::mt19937 rng(2);
	std::normal_distribution<double> shake(0.0, 1.5);
	// The last stretch lies within the first kSpeedSamples samples.
	const std::pair<double, double> stretches[] = {{5.0, 50.0}, {5.0, 115.0}, {0.2, 2.8}};
	for (const auto &[first, last] : stretches) {
		std::vector<double> event_times;
		std::vector<double> arcs;
		const double shake_scale = last < 5.0 ? 0.1 : 1.0;
		for (int e = 0; e <= 30; ++e) {
			event_times.push_back(e / 120.0);
			arcs.push_back(std::clamp(first + (last - first) * e / 30.0 + (e > 0 ? shake_scale * shake(rng) : 0.0), 0.0, path.length()));
		}
		std::vector<double> speeds;
		for (std::size_t e = 1; e < arcs.size(); ++e) {
			const std::size_t j = path.segment_at(arcs[e]);
			const std::size_t lo = j >= 3 ? j - 3 : 0;
			const std::size_t hi = std::min<std::size_t>(path.size() - 1, j + 4);
			speeds.push_back((path.arcs()[hi] - path.arcs()[lo]) / (path.times()[hi] - path.times()[lo]));
		}
		std::sort(speeds.begin(), speeds.end());
		const double speed = speeds[speeds.size() / 2];
		const double lambda = 2.0 * (4.0 - kSteadyVariance) / (speed * speed);
		std::vector<double> source;
		for (const double a : arcs) {
			source.push_back(path.time_at(a));
		}
		std::vector<double> want = source;
		const std::vector<double> x =
		        trend_filter({event_times.begin() + 1, event_times.end() - 1}, {source.begin() + 1, source.end() - 1}, lambda);
		for (std::size_t k = 0; k < x.size(); ++k) {
			want[k + 1] = std::clamp(x[k], path.start_time(), path.end_time());
		}
		// Copies with no room beyond their events: a read past them is caught.
		const std::vector<double> exact_times(event_times.begin(), event_times.end());
		const std::vector<double> exact_arcs(arcs.begin(), arcs.end());
		const std::vector<double> out = trend_times(path, exact_times, exact_arcs, 2.0, 4.0);
		ASSERT_EQ(out.size(), want.size());
		for (std::size_t i = 0; i < out.size(); ++i) {
			EXPECT_NEAR(out[i], want[i], 1e-12) << "events up to arc " << last << ", event " << i << ", speed " << speed;
		}
	}
}

} // namespace
} // namespace dragimation
