// The whole-drag fit against a reference written here, on small random
// paths, hands and bands: the reference knows only what path_fit.h says. Each
// event may go to a sample within band of its live arc (the press to its own
// sample), the samples never go back, and the assignment is the one of least
// summed squared distance (to the path, or where the hand cuts a corner to
// the nearer of the path and the rounded copy); each event then goes to the
// nearest point of the segments beside its sample. The reference finds the
// assignment by a plain dynamic programme over every pair of samples, the
// nearest points by golden-section search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/path_fit.h"

namespace dragimation {
namespace {

double d2(Vec3 a, Vec3 b) {
	return dot(a - b, a - b);
}

// The arc of the point of segment [a, b] (arcs sa, sb) nearest to p, and its
// squared distance, by golden-section search.
std::pair<double, double> nearest_on(Vec3 p, Vec3 a, Vec3 b, double sa, double sb) {
	const auto f = [&](double u) { return d2(p, a + (b - a) * u); };
	const double r = (std::sqrt(5.0) - 1.0) / 2.0;
	double lo = 0.0;
	double hi = 1.0;
	for (int i = 0; i < 80; ++i) {
		const double c = hi - r * (hi - lo);
		const double d = lo + r * (hi - lo);
		(f(c) < f(d) ? hi : lo) = (f(c) < f(d) ? d : c);
	}
	double u = 0.5 * (lo + hi);
	for (double end : {0.0, 1.0}) {
		if (f(end) < f(u)) {
			u = end;
		}
	}
	return {sa + (sb - sa) * u, f(u)};
}

struct Fit {
	std::vector<double> arcs;
	std::vector<bool> cut;
};

Fit reference_fit(const MotionPath &path, const std::vector<Vec3> &cursors, const std::vector<double> &live, double band,
        const std::vector<Vec3> &rounded) {
	const auto &pts = path.projection_points();
	const auto &arcs = path.arcs();
	const std::size_t m = pts.size();
	const std::size_t n = cursors.size();
	// The press's sample: the first at or after its arc.
	std::size_t press = m - 1;
	for (std::size_t j = 0; j < m; ++j) {
		if (arcs[j] >= live[0]) {
			press = j;
			break;
		}
	}
	const auto allowed = [&](std::size_t i, std::size_t j) {
		return i == 0 ? j == press : (j >= press && std::abs(arcs[j] - live[i]) <= band);
	};
	// Each event's offset from the path: from its nearest allowed sample.
	std::vector<Vec3> off(n);
	for (std::size_t i = 0; i < n; ++i) {
		double nearest = HUGE_VAL;
		for (std::size_t j = 0; j < m; ++j) {
			if (allowed(i, j) && d2(cursors[i], pts[j]) < nearest) {
				nearest = d2(cursors[i], pts[j]);
				off[i] = cursors[i] - pts[j];
			}
		}
	}
	Fit fit;
	fit.cut.assign(n, false);
	if (rounded.size() == m) {
		for (std::size_t i = 1; i < n; ++i) {
			Vec3 sum{};
			int count = 0;
			for (std::size_t e = 1; e < n; ++e) {
				if (e + kCutEvents >= i && e <= i + kCutEvents) {
					sum = sum + off[e];
					++count;
				}
			}
			const Vec3 mean = sum * (1.0 / count);
			fit.cut[i] = dot(mean, mean) > kOnPath * kOnPath;
		}
	}
	const auto cost = [&](std::size_t i, std::size_t j) {
		double c = d2(cursors[i], pts[j]);
		if (fit.cut[i]) {
			c = std::min(c, d2(cursors[i], rounded[j]));
		}
		return c;
	};
	// best[i][j]: the least cost of events 0..i with event i at sample j.
	std::vector<std::vector<double>> best(n, std::vector<double>(m, HUGE_VAL));
	std::vector<std::vector<std::size_t>> from(n, std::vector<std::size_t>(m, 0));
	best[0][press] = cost(0, press);
	for (std::size_t i = 1; i < n; ++i) {
		for (std::size_t j = 0; j < m; ++j) {
			if (!allowed(i, j)) {
				continue;
			}
			for (std::size_t k = 0; k <= j; ++k) {
				if (best[i - 1][k] + cost(i, j) < best[i][j]) {
					best[i][j] = best[i - 1][k] + cost(i, j);
					from[i][j] = k;
				}
			}
		}
	}
	std::size_t j = 0;
	for (std::size_t k = 0; k < m; ++k) {
		if (best[n - 1][k] < best[n - 1][j]) {
			j = k;
		}
	}
	std::vector<std::size_t> chosen(n);
	for (std::size_t i = n; i-- > 0;) {
		chosen[i] = j;
		j = from[i][j];
	}
	fit.arcs.assign(n, live[0]);
	for (std::size_t i = 1; i < n; ++i) {
		const std::size_t s = chosen[i];
		const bool on_rounded = fit.cut[i] && d2(cursors[i], rounded[s]) < d2(cursors[i], pts[s]);
		const std::vector<Vec3> &q = on_rounded ? rounded : pts;
		std::pair<double, double> near{arcs[s], d2(cursors[i], q[s])};
		for (std::size_t a = s > 0 ? s - 1 : 0; a < s + 1 && a + 1 < m; ++a) {
			const auto candidate = nearest_on(cursors[i], q[a], q[a + 1], arcs[a], arcs[a + 1]);
			if (candidate.second < near.second) {
				near = candidate;
			}
		}
		fit.arcs[i] = near.first;
	}
	return fit;
}

// A small random path: a random walk of a few strokes, resampled.
MotionPath random_path(std::mt19937 &rng) {
	std::uniform_real_distribution<double> step(-30.0, 30.0);
	std::uniform_int_distribution<int> strokes(2, 5);
	std::vector<double> times{0.0};
	std::vector<Vec3> points{{0.0, 0.0, 0.0}};
	const int count = strokes(rng);
	for (int i = 1; i <= count; ++i) {
		times.push_back(i);
		points.push_back(points.back() + Vec3{step(rng), step(rng), 0.0});
	}
	std::uniform_real_distribution<double> spacing(3.0, 8.0);
	MotionPath path;
	EXPECT_TRUE(path.build(times, points, spacing(rng), 0.0).ok());
	return path;
}

TEST(PathFitProperty, IsTheLeastCostMonotoneAssignmentOnRandomInput) {
	std::mt19937 rng(44);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	std::normal_distribution<double> normal(0.0, 1.0);
	int trials = 0;
	int with_cuts = 0;
	int cut_changed = 0;
	for (int trial = 0; trial < 400; ++trial) {
		const MotionPath path = random_path(rng);
		if (path.size() < 3 || path.size() > 40) {
			continue;
		}
		const double length = path.length();
		const std::size_t n = 3 + static_cast<std::size_t>(unit(rng) * 8.0);
		// The hand: along the path in order, shaking, sometimes off to one
		// side for a while (cutting a corner).
		std::vector<double> along(n);
		for (double &s : along) {
			s = length * unit(rng);
		}
		std::sort(along.begin(), along.end());
		const Vec3 side{6.0 * normal(rng), 6.0 * normal(rng), 0.0};
		const double shake = 3.0 * unit(rng);
		std::vector<Vec3> cursors;
		std::vector<double> live;
		for (std::size_t i = 0; i < n; ++i) {
			Vec3 c = path.point_at(along[i]) + Vec3{shake * normal(rng), shake * normal(rng), 0.0};
			if (unit(rng) < 0.5) {
				c = c + side;
			}
			cursors.push_back(c);
			// The live arcs: forward only, near the hand's, some way off.
			const double guess = std::clamp(along[i] + 10.0 * normal(rng), 0.0, length);
			live.push_back(i == 0 ? along[0] : std::max(live.back(), guess));
		}
		double widest = 0.0;
		for (std::size_t j = 1; j < path.size(); ++j) {
			widest = std::max(widest, path.arcs()[j] - path.arcs()[j - 1]);
		}
		const double band = unit(rng) < 0.3 ? 2.0 * length : widest + (length / 2.0) * unit(rng);
		std::vector<Vec3> rounded;
		if (unit(rng) < 0.5) {
			MotionPath copy;
			EXPECT_TRUE(path.smoothed_copy(2.0 + 8.0 * unit(rng), &copy).ok());
			rounded = copy.projection_points();
		} else {
			for (const Vec3 &q : path.projection_points()) {
				rounded.push_back(q + Vec3{4.0 * normal(rng), 4.0 * normal(rng), 0.0});
			}
		}
		const Fit ref = reference_fit(path, cursors, live, band, rounded);
		const std::vector<double> got = fit_arcs(path, cursors, live, band, rounded);
		ASSERT_EQ(got.size(), n);
		std::ostringstream why;
		for (std::size_t i = 0; i < n; ++i) {
			if (!(std::abs(got[i] - ref.arcs[i]) < 1e-6)) {
				why << " event " << i << ": " << got[i] << " not " << ref.arcs[i] << (ref.cut[i] ? " (cutting)" : "") << ";";
			}
		}
		EXPECT_TRUE(why.str().empty()) << "trial " << trial << ", " << n << " events, " << path.size() << " samples, band " << band << ":"
		                               << why.str();
		// Without the rounded copy the reference is the plain fit.
		const Fit plain = reference_fit(path, cursors, live, band, {});
		const std::vector<double> got_plain = fit_arcs(path, cursors, live, band);
		for (std::size_t i = 0; i < n; ++i) {
			EXPECT_NEAR(got_plain[i], plain.arcs[i], 1e-6) << "trial " << trial << " event " << i << " without the rounded copy";
		}
		++trials;
		if (std::count(ref.cut.begin(), ref.cut.end(), true) > 0) {
			++with_cuts;
			cut_changed += ref.arcs != plain.arcs ? 1 : 0;
		}
	}
	// The random input covers what it is meant to.
	EXPECT_GT(trials, 200);
	EXPECT_GT(with_cuts, trials / 5);
	EXPECT_GT(cut_changed, trials / 10);
}

} // namespace
} // namespace dragimation
