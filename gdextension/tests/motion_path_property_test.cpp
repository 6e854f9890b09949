// The motion path against references written here, on random input paths
// that speed up, slow down and stand still: every resampled point lies on
// the input polyline at its arc length, at a time the feature was there; the
// regular spacing is all there; the lookups agree with a scan of every
// sample; the smoothing is three box passes, each a plain mean over the
// window the header describes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/motion_path.h"

namespace dragimation {
namespace {

struct Input {
	std::vector<double> times;
	std::vector<Vec3> points;
	std::vector<double> cumulative;
};

// A random walk with slow stretches (many samples a pixel apart), fast ones
// and holds (the same point for a while).
Input random_input(std::mt19937 &rng) {
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	Input in;
	Vec3 p{0.0, 0.0, 0.0};
	double t = 0.0;
	const int n = 2 + static_cast<int>(unit(rng) * 40.0);
	for (int i = 0; i < n; ++i) {
		in.times.push_back(t);
		in.points.push_back(p);
		in.cumulative.push_back(i == 0 ? 0.0 : in.cumulative.back() + length(p - in.points[in.points.size() - 2]));
		const double roll = unit(rng);
		const double reach = roll < 0.2 ? 0.0 : (roll < 0.6 ? 0.7 * unit(rng) : 15.0 * unit(rng));
		const double angle = 6.283185307179586 * unit(rng);
		p = p + Vec3{reach * std::cos(angle), reach * std::sin(angle), 0.0};
		t += unit(rng) < 0.1 ? 0.0 : 0.1 * unit(rng);
	}
	if (!(in.cumulative.back() > 0.0)) {
		in.times.push_back(t + 0.1);
		in.points.push_back(in.points.back() + Vec3{5.0, 0.0, 0.0});
		in.cumulative.push_back(in.cumulative.back() + 5.0);
	}
	return in;
}

// The point on the input polyline at arc s, and the earliest and latest
// times the feature is there.
struct Where {
	Vec3 point;
	double first;
	double last;
};

Where on_input(const Input &in, double s) {
	Where w{in.points.back(), HUGE_VAL, -HUGE_VAL};
	bool found = false;
	for (std::size_t k = 0; k + 1 < in.points.size(); ++k) {
		const double a = in.cumulative[k];
		const double b = in.cumulative[k + 1];
		if (s < a - 1e-9 || s > b + 1e-9) {
			continue;
		}
		const double u = b > a ? std::clamp((s - a) / (b - a), 0.0, 1.0) : 0.0;
		const double t = in.times[k] + (in.times[k + 1] - in.times[k]) * (b > a ? u : 0.0);
		if (!found) {
			w.point = lerp(in.points[k], in.points[k + 1], u);
			found = true;
		}
		w.first = std::min(w.first, t);
		w.last = std::max({w.last, t, b > a ? t : in.times[k + 1]});
	}
	return w;
}

TEST(MotionPathProperty, EverySampleLiesOnTheInputAtATimeTheFeatureWasThere) {
	std::mt19937 rng(3);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	int kept_inputs = 0;
	for (int trial = 0; trial < 300; ++trial) {
		const Input in = random_input(rng);
		const double spacing = 0.5 + 4.0 * unit(rng);
		MotionPath path;
		ASSERT_TRUE(path.build(in.times, in.points, spacing, 0.0).ok()) << "trial " << trial;
		const double total = in.cumulative.back();
		const auto &arcs = path.arcs();
		EXPECT_NEAR(path.length(), total, 1e-9 * (1.0 + total));
		EXPECT_EQ(arcs.front(), 0.0);
		EXPECT_EQ(path.start_time(), in.times.front());
		// A hold at the end is the time the feature arrived there.
		EXPECT_EQ(path.end_time(), on_input(in, total).first);
		// The regular spacing: ceil(total / spacing) intervals of equal length.
		const std::size_t intervals = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(total / spacing - 1e-9)));
		const double step = total / static_cast<double>(intervals);
		std::size_t on_grid = 0;
		for (std::size_t j = 0; j < path.size(); ++j) {
			const double s = arcs[j];
			const double nearest = std::round(s / step) * step;
			const bool grid = std::abs(s - nearest) < 1e-9 * (1.0 + total);
			const bool input = std::any_of(
			        in.cumulative.begin(), in.cumulative.end(), [&](double c) { return std::abs(c - s) < 1e-9 * (1.0 + total); });
			on_grid += grid ? 1 : 0;
			kept_inputs += !grid && input ? 1 : 0;
			EXPECT_TRUE(grid || input) << "trial " << trial << " sample " << j << " at arc " << s;
			const Where w = on_input(in, s);
			EXPECT_LT(length(path.points()[j] - w.point), 1e-6) << "trial " << trial << " sample " << j;
			EXPECT_GE(path.times()[j], w.first - 1e-9) << "trial " << trial << " sample " << j;
			EXPECT_LE(path.times()[j], w.last + 1e-9) << "trial " << trial << " sample " << j;
			if (j > 0) {
				EXPECT_GE(arcs[j], arcs[j - 1]) << "trial " << trial;
				EXPECT_GE(path.times()[j], path.times()[j - 1]) << "trial " << trial;
			}
		}
		EXPECT_EQ(on_grid, intervals + 1) << "trial " << trial;
	}
	EXPECT_GT(kept_inputs, 100) << "slow stretches keep their samples";
}

// Several input samples within one spacing are kept; a lone one is not (the
// spacing's own point already lies there on the straight line).
// A resampled point at the end of an input segment is interpolated there,
// and t0 + (t1 - t0) can round above t1: a time the feature never had, past
// the animation's end at the path's end, and where the feature then jumps
// (the next segment in no time) one the next point's time would go back from.
TEST(MotionPathProperty, TimesNeverGoBackWhereInterpolationRoundsUp) {
	std::mt19937 rng(11);
	std::uniform_real_distribution<double> early(0.0, 1.0);
	std::uniform_real_distribution<double> late(1.0, 10.0);
	int rounded_up = 0;
	for (int trial = 0; trial < 2000; ++trial) {
		const double a = early(rng);
		const double b = late(rng);
		rounded_up += a + (b - a) > b ? 1 : 0;
		MotionPath path;
		ASSERT_TRUE(path.build({a, b, b}, {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, 1.0, 0.0).ok());
		const auto &times = path.times();
		for (std::size_t j = 1; j < times.size(); ++j) {
			ASSERT_GE(times[j], times[j - 1]) << "times " << a << ", " << b << ", sample " << j;
		}
		EXPECT_EQ(times.back(), b) << "the end time is the feature's";
		EXPECT_EQ(path.time_at(path.length()), b);
	}
	EXPECT_GT(rounded_up, 10) << "the rounding was met";
}

TEST(MotionPathProperty, SamplesAreKeptWhereSeveralFallInOneSpacing) {
	MotionPath path;
	const std::vector<double> times{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
	const std::vector<Vec3> points{{0, 0, 0}, {0.5, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2.3, 0, 0}, {2.6, 0, 0}, {3, 0, 0}};
	ASSERT_TRUE(path.build(times, points, 1.0, 0.0).ok());
	const std::vector<double> want_arcs{0.0, 1.0, 2.0, 2.3, 2.6, 3.0};
	ASSERT_EQ(path.size(), want_arcs.size());
	for (std::size_t j = 0; j < want_arcs.size(); ++j) {
		EXPECT_NEAR(path.arcs()[j], want_arcs[j], 1e-12) << j;
	}
	EXPECT_NEAR(path.times()[3], 0.4, 1e-12);
	EXPECT_NEAR(path.times()[4], 0.5, 1e-12);
}

TEST(MotionPathProperty, LookupsAgreeWithAScanOfEverySample) {
	std::mt19937 rng(12);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	for (int trial = 0; trial < 200; ++trial) {
		const Input in = random_input(rng);
		MotionPath path;
		ASSERT_TRUE(path.build(in.times, in.points, 0.5 + 3.0 * unit(rng), 0.0).ok());
		const auto &arcs = path.arcs();
		const auto &times = path.times();
		for (int probe = 0; probe < 20; ++probe) {
			const double s = (1.2 * unit(rng) - 0.1) * path.length();
			// The last sample interval whose start is at or before s.
			std::size_t i = 0;
			for (std::size_t k = 0; k + 1 < arcs.size(); ++k) {
				if (arcs[k] <= s) {
					i = k;
				}
			}
			EXPECT_EQ(path.segment_at(s), i) << "trial " << trial << " arc " << s;
			const double span = arcs[i + 1] - arcs[i];
			const double u = span > 0.0 ? std::clamp((s - arcs[i]) / span, 0.0, 1.0) : 0.0;
			EXPECT_NEAR(path.time_at(s), times[i] + (times[i + 1] - times[i]) * u, 1e-12) << "trial " << trial << " arc " << s;
			EXPECT_LT(length(path.point_at(s) - lerp(path.points()[i], path.points()[i + 1], u)), 1e-9) << "trial " << trial;
			// The first arc at which time t is reached.
			const double t = path.start_time() + (1.2 * unit(rng) - 0.1) * (path.end_time() - path.start_time());
			double want = arcs.back();
			if (t <= times.front()) {
				want = 0.0;
			} else {
				for (std::size_t k = 0; k < times.size(); ++k) {
					if (times[k] >= std::min(t, times.back())) {
						want = (k == 0 || times[k] == std::min(t, times.back()))
						               ? arcs[k]
						               : arcs[k - 1] + (arcs[k] - arcs[k - 1]) * (t - times[k - 1]) / (times[k] - times[k - 1]);
						break;
					}
				}
			}
			EXPECT_NEAR(path.arc_at_time(t), want, 1e-9) << "trial " << trial << " time " << t;
		}
	}
}

// One box pass by the header of box_pass: the ends stay; every inner sample
// becomes the mean of the samples whose arc is within the reach of its own,
// the reach shrunk to its distance from the nearer end.
std::vector<Vec3> box(const std::vector<double> &arcs, const std::vector<Vec3> &in, double reach) {
	std::vector<Vec3> out = in;
	for (std::size_t i = 1; i + 1 < in.size(); ++i) {
		const double room = std::min({reach, arcs[i] - arcs.front(), arcs.back() - arcs[i]});
		Vec3 sum{};
		int count = 0;
		for (std::size_t k = 0; k < in.size(); ++k) {
			if (std::abs(arcs[k] - arcs[i]) <= room) {
				sum = sum + in[k];
				++count;
			}
		}
		out[i] = sum * (1.0 / count);
	}
	return out;
}

TEST(MotionPathProperty, SmoothingIsThreeBoxPasses) {
	std::mt19937 rng(6);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	for (int trial = 0; trial < 150; ++trial) {
		const Input in = random_input(rng);
		const double sigma = 0.5 + 12.0 * unit(rng);
		MotionPath path;
		ASSERT_TRUE(path.build(in.times, in.points, 0.5 + 3.0 * unit(rng), sigma).ok());
		if (path.size() < 3) {
			EXPECT_EQ(path.projection_points().size(), path.points().size());
			continue;
		}
		const std::vector<Vec3> want = box(path.arcs(), box(path.arcs(), box(path.arcs(), path.points(), sigma), sigma), sigma);
		ASSERT_EQ(path.projection_points().size(), want.size());
		for (std::size_t i = 0; i < want.size(); ++i) {
			EXPECT_LT(length(path.projection_points()[i] - want[i]), 1e-9) << "trial " << trial << " sample " << i;
		}
	}
}

// The smallest path smoothing changes: three samples, the middle one the
// mean of all three once the reach covers the ends (each pass keeps the ends).
TEST(MotionPathProperty, ThreeSamplesAreSmoothed) {
	MotionPath path;
	ASSERT_TRUE(path.build({0.0, 1.0, 2.0}, {{0, 0, 0}, {30, 40, 0}, {60, 0, 0}}, 50.0, 100.0).ok());
	ASSERT_EQ(path.size(), 3u);
	const Vec3 middle = path.projection_points()[1];
	// Each pass: (a + m + b) / 3 with the ends fixed, three times over.
	double y = 40.0;
	for (int pass = 0; pass < 3; ++pass) {
		y = y / 3.0;
	}
	EXPECT_NEAR(middle.x, 30.0, 1e-12);
	EXPECT_NEAR(middle.y, y, 1e-12);
	EXPECT_EQ(path.points()[1].y, 40.0) << "the path's own points stay";
}

// A path not built answers every question with zeros, reading nothing.
TEST(MotionPathProperty, APathNotBuiltAnswersZeros) {
	const MotionPath path;
	EXPECT_TRUE(path.empty());
	EXPECT_EQ(path.size(), 0u);
	EXPECT_EQ(path.length(), 0.0);
	EXPECT_EQ(path.start_time(), 0.0);
	EXPECT_EQ(path.end_time(), 0.0);
	EXPECT_EQ(path.segment_at(3.0), 0u);
	EXPECT_EQ(path.time_at(3.0), 0.0);
	EXPECT_EQ(path.arc_at_time(3.0), 0.0);
	const Vec3 p = path.point_at(3.0);
	EXPECT_EQ(p.x, 0.0);
	EXPECT_EQ(p.y, 0.0);
}

} // namespace
} // namespace dragimation
