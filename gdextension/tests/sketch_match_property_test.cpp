// The sketch match against a reference written here, on random curves whose
// feature or pen now and then stands still (or whose clock does): salient
// points cut both curves into segments matched in order, and a point of the
// path at a fraction of its segment's arc length (of its time where the
// feature stands still) takes the stroke's time at that fraction of the
// matching segment: the last time the pen had not gone further (the pen
// time where the pen stood still there). And the order check: salient points
// strictly increasing, inside their curve, as many on both, or nothing is
// written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "core/sketch_match.h"

namespace dragimation {
namespace {

std::vector<double> arcs_of(const TimedCurve &c) {
	std::vector<double> arcs{0.0};
	for (std::size_t i = 1; i < c.points.size(); ++i) {
		const Vec3 d = c.points[i] - c.points[i - 1];
		arcs.push_back(arcs.back() + std::sqrt(d.x * d.x + d.y * d.y));
	}
	return arcs;
}

// The stroke's time at arc s between its points lo and hi: the latest time
// at which it had not gone past s.
double stroke_time(const TimedCurve &stroke, const std::vector<double> &arcs, std::size_t lo, std::size_t hi, double s) {
	double latest = stroke.times[lo];
	for (std::size_t k = lo; k < hi; ++k) {
		if (arcs[k] > s) {
			continue;
		}
		if (arcs[k + 1] <= s) {
			latest = std::max(latest, stroke.times[k + 1]);
		} else {
			const double u = (s - arcs[k]) / (arcs[k + 1] - arcs[k]);
			latest = std::max(latest, stroke.times[k] + (stroke.times[k + 1] - stroke.times[k]) * u);
		}
	}
	return latest;
}

std::vector<double> reference_match(
        const TimedCurve &path, const std::vector<std::size_t> &ps, const TimedCurve &stroke, const std::vector<std::size_t> &ss) {
	std::vector<std::size_t> pb{0};
	pb.insert(pb.end(), ps.begin(), ps.end());
	pb.push_back(path.points.size() - 1);
	std::vector<std::size_t> sb{0};
	sb.insert(sb.end(), ss.begin(), ss.end());
	sb.push_back(stroke.points.size() - 1);
	const std::vector<double> pa = arcs_of(path);
	const std::vector<double> sa = arcs_of(stroke);
	std::vector<double> out(path.points.size());
	for (std::size_t seg = 0; seg + 1 < pb.size(); ++seg) {
		const std::size_t a = pb[seg];
		const std::size_t b = pb[seg + 1];
		for (std::size_t i = a; i <= b; ++i) {
			double u = 0.0;
			if (pa[b] > pa[a]) {
				u = (pa[i] - pa[a]) / (pa[b] - pa[a]);
			} else if (path.times[b] > path.times[a]) {
				u = (path.times[i] - path.times[a]) / (path.times[b] - path.times[a]);
			}
			const double t0 = stroke.times[sb[seg]];
			const double t1 = stroke.times[sb[seg + 1]];
			if (sa[sb[seg + 1]] > sa[sb[seg]]) {
				out[i] = stroke_time(stroke, sa, sb[seg], sb[seg + 1], sa[sb[seg]] + u * (sa[sb[seg + 1]] - sa[sb[seg]]));
			} else {
				out[i] = t0 + u * (t1 - t0);
			}
		}
	}
	return out;
}

// A random curve of n points: mostly moving, sometimes standing still, its
// clock now and then not moving between two points.
TimedCurve random_curve(std::mt19937 &rng, std::size_t n, double scale = 1.0) {
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	TimedCurve c;
	Vec3 p{100.0 * unit(rng), 100.0 * unit(rng), 0.0};
	double t = unit(rng);
	for (std::size_t i = 0; i < n; ++i) {
		c.points.push_back(p);
		c.times.push_back(t);
		if (unit(rng) > 0.2) {
			p = p + Vec3{20.0 * unit(rng) - 10.0, 20.0 * unit(rng) - 10.0, 0.0} * scale;
		}
		if (unit(rng) > 0.1) {
			t += 0.5 * unit(rng);
		}
	}
	return c;
}

// count strictly increasing indices inside (0, n - 1), at random.
std::vector<std::size_t> random_salient(std::mt19937 &rng, std::size_t n, std::size_t count) {
	std::vector<std::size_t> inside;
	for (std::size_t i = 1; i + 1 < n; ++i) {
		inside.push_back(i);
	}
	std::shuffle(inside.begin(), inside.end(), rng);
	inside.resize(std::min(count, inside.size()));
	std::sort(inside.begin(), inside.end());
	return inside;
}

TEST(SketchMatchProperty, EveryPathPointTakesTheStrokeTimeAtItsFraction) {
	std::mt19937 rng(33);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	int still_path = 0;
	int still_pen = 0;
	for (int trial = 0; trial < 400; ++trial) {
		const std::size_t count = static_cast<std::size_t>(unit(rng) * 5.0);
		// Now and then curves a pixel or less long: nothing is a whole pixel.
		const double scale = trial % 4 == 0 ? 0.01 : 1.0;
		const TimedCurve path = random_curve(rng, count + 2 + static_cast<std::size_t>(unit(rng) * 30.0), scale);
		const TimedCurve stroke = random_curve(rng, count + 2 + static_cast<std::size_t>(unit(rng) * 60.0), trial % 8 == 0 ? 0.01 : 1.0);
		const std::vector<std::size_t> ps = random_salient(rng, path.points.size(), count);
		const std::vector<std::size_t> ss = random_salient(rng, stroke.points.size(), count);
		std::vector<double> out;
		ASSERT_TRUE(match_sketch(path, ps, stroke, ss, &out).ok()) << "trial " << trial;
		const std::vector<double> want = reference_match(path, ps, stroke, ss);
		ASSERT_EQ(out.size(), want.size());
		for (std::size_t i = 0; i < out.size(); ++i) {
			EXPECT_NEAR(out[i], want[i], 1e-9) << "trial " << trial << " point " << i;
		}
		for (std::size_t i = 1; i < path.points.size(); ++i) {
			still_path += path.points[i].x == path.points[i - 1].x ? 1 : 0;
		}
		for (std::size_t i = 1; i < stroke.points.size(); ++i) {
			still_pen += stroke.points[i].x == stroke.points[i - 1].x ? 1 : 0;
		}
	}
	EXPECT_GT(still_path, 300);
	EXPECT_GT(still_pen, 600);
}

// A segment where the feature stands still and no time passes takes the
// stroke's time at its start, not a number that is not one.
TEST(SketchMatchProperty, ASegmentWithoutLengthOrTimeTakesItsStart) {
	TimedCurve path{{0.0, 1.0, 1.0, 1.0, 2.0}, {{0, 0, 0}, {10, 0, 0}, {10, 0, 0}, {10, 0, 0}, {20, 0, 0}}};
	TimedCurve stroke{{0.0, 0.5, 1.0, 1.5, 2.0}, {{0, 0, 0}, {5, 0, 0}, {6, 0, 0}, {8, 0, 0}, {10, 0, 0}}};
	std::vector<double> out;
	ASSERT_TRUE(match_sketch(path, {1, 3}, stroke, {1, 2}, &out).ok());
	ASSERT_EQ(out.size(), 5u);
	for (double t : out) {
		EXPECT_TRUE(std::isfinite(t));
	}
	EXPECT_DOUBLE_EQ(out[1], 0.5);
	EXPECT_DOUBLE_EQ(out[2], 0.5) << "the still segment's inner point: the stroke's time at the segment's start";
	EXPECT_DOUBLE_EQ(out[3], 1.0);
	EXPECT_DOUBLE_EQ(out[4], 2.0);
}

// The order check, by the header: for the path's salient points, then the
// stroke's, the first that is at an end or outside its curve is
// invalid_argument, the first not after the one before it unsorted; then a
// count that differs is invalid_argument; on any of them nothing is written.
TEST(SketchMatchProperty, SalientPointsMustBeInOrderInsideAndAsManyOnBoth) {
	std::mt19937 rng(5);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	const auto expected = [](const std::vector<std::size_t> &salient, std::size_t n) {
		for (std::size_t i = 0; i < salient.size(); ++i) {
			if (salient[i] == 0 || salient[i] >= n - 1) {
				return Code::invalid_argument;
			}
			if (i > 0 && salient[i] <= salient[i - 1]) {
				return Code::unsorted;
			}
		}
		return Code::ok;
	};
	int refused = 0;
	for (int trial = 0; trial < 600; ++trial) {
		const TimedCurve path = random_curve(rng, 3 + static_cast<std::size_t>(unit(rng) * 6.0));
		const TimedCurve stroke = random_curve(rng, 3 + static_cast<std::size_t>(unit(rng) * 6.0));
		const auto indices = [&](std::size_t n) {
			std::vector<std::size_t> v(static_cast<std::size_t>(unit(rng) * 4.0));
			for (std::size_t &i : v) {
				i = static_cast<std::size_t>(unit(rng) * static_cast<double>(n + 1));
			}
			if (unit(rng) < 0.5) {
				std::sort(v.begin(), v.end());
			}
			return v;
		};
		const std::vector<std::size_t> ps = indices(path.points.size());
		const std::vector<std::size_t> ss = unit(rng) < 0.3 ? ps : indices(stroke.points.size());
		Code want = expected(ps, path.points.size());
		if (want == Code::ok) {
			want = expected(ss, stroke.points.size());
		}
		if (want == Code::ok && ps.size() != ss.size()) {
			want = Code::invalid_argument;
		}
		std::vector<double> out{42.0};
		const Status s = match_sketch(path, ps, stroke, ss, &out);
		EXPECT_EQ(s.code, want) << "trial " << trial << ": " << s.message;
		if (want != Code::ok) {
			EXPECT_EQ(out, std::vector<double>{42.0}) << "trial " << trial << ": nothing written";
			++refused;
		} else {
			EXPECT_EQ(out.size(), path.points.size()) << "trial " << trial;
		}
	}
	EXPECT_GT(refused, 200);
	EXPECT_LT(refused, 550);
}

} // namespace
} // namespace dragimation
