#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

#include "core/drag_projector.h"
#include "eq1_reference.h"
#include "test_paths.h"

namespace dragimation {
namespace {

MotionPath build(const testing::Samples &s, double spacing = 1.0, double sigma = 0.0) {
	MotionPath path;
	EXPECT_TRUE(path.build(s.times, s.points, spacing, sigma).ok());
	return path;
}

TEST(DragProjector, StartsOnlyNearTheFeature) {
	const MotionPath path = build(testing::line(100.0, 1.0, 2));
	DragProjector p;
	p.set_path(&path);
	EXPECT_FALSE(p.begin({50.0, 30.0, 0.0}, 24.0, 0.0).ok());
	EXPECT_FALSE(p.active());
	EXPECT_TRUE(p.begin({3.0, 4.0, 0.0}, 24.0, 0.0).ok());
	EXPECT_TRUE(p.active());
	// Starting mid-path: the feature is at arc 50.
	EXPECT_FALSE(p.begin({0.0, 0.0, 0.0}, 24.0, 50.0).ok());
	EXPECT_TRUE(p.begin({45.0, 0.0, 0.0}, 24.0, 50.0).ok());
}

TEST(DragProjector, ProjectsOntoSegmentsNotSamples) {
	const MotionPath path = build(testing::line(100.0, 1.0, 2), 10.0);
	DragProjector p;
	p.set_path(&path);
	ASSERT_TRUE(p.begin({0, 0, 0}, 24.0, 0.0).ok());
	const Projection r = p.move({12.5, 3.0, 0.0});
	EXPECT_TRUE(r.moved);
	EXPECT_NEAR(r.arc, 12.5, 1e-9);
	EXPECT_NEAR(r.time, 0.125, 1e-9);
}

TEST(DragProjector, ForwardOnly) {
	const MotionPath path = build(testing::line(100.0, 1.0, 2));
	DragProjector p;
	p.set_path(&path);
	ASSERT_TRUE(p.begin({0, 0, 0}, 24.0, 0.0).ok());
	EXPECT_NEAR(p.move({40.0, 0, 0}).arc, 40.0, 1e-9);
	const Projection back = p.move({10.0, 0, 0});
	EXPECT_FALSE(back.moved);
	EXPECT_NEAR(back.arc, 40.0, 1e-9);
	EXPECT_NEAR(p.move({60.0, 0, 0}).arc, 60.0, 1e-9);
}

// A looping clip's path is dragged across its seam as the loop laid twice
// (timing/loop_seam.gd): the forward-only rule needs no exception. Passing
// the seam point, where the path's start lies under its end, the drag goes
// on into the second round instead of back to the start, and a hand shaking
// back over the seam does not take it back.
TEST(DragProjector, CrossesALoopsSeamForwardOnItsSecondRound) {
	testing::Samples twice;
	const double kPi = std::acos(-1.0);
	const int per_round = 400;
	for (int i = 0; i <= 2 * per_round; ++i) {
		const double t = static_cast<double>(i) / per_round; // two rounds of a 1 s loop
		twice.times.push_back(t);
		twice.points.push_back({100.0 * std::cos(2.0 * kPi * t), 100.0 * std::sin(2.0 * kPi * t), 0.0});
	}
	const MotionPath path = build(twice);
	DragProjector p;
	p.set_path(&path);
	const auto on_circle = [&](double t) { return Vec3{100.0 * std::cos(2.0 * kPi * t), 100.0 * std::sin(2.0 * kPi * t), 0.0}; };
	ASSERT_TRUE(p.begin(on_circle(0.75), 24.0, path.arc_at_time(0.75)).ok());
	double previous = 0.75;
	for (int e = 1; e <= 500; ++e) {
		const double target = 0.75 + 0.5 * e / 500.0;
		const Projection r = p.move(on_circle(target));
		EXPECT_GE(r.time, previous) << "event " << e;
		EXPECT_NEAR(r.time, target, 2e-3) << "event " << e;
		previous = r.time;
	}
	EXPECT_NEAR(p.move(on_circle(0.99)).time, 1.25, 2e-3) << "no way back over the seam";
	EXPECT_NEAR(p.move(on_circle(1.3)).time, 1.3, 2e-3);
}

// A performer whose cursor is exactly on the path at the target's pace is
// reproduced exactly, for any k (no lag behind the cursor).
class PerfectPerformer : public ::testing::TestWithParam<double> {};

TEST_P(PerfectPerformer, ReachesEveryPointWithoutLag) {
	const MotionPath path = build(testing::bounces(4, 4.0, 80));
	DragProjector p;
	p.set_path(&path);
	p.set_k(GetParam());
	ASSERT_TRUE(p.begin(path.point_at(0.0), 24.0, 0.0).ok());
	double worst = 0.0;
	const int events = 400;
	for (int e = 1; e <= events; ++e) {
		const double s = path.length() * e / events;
		const Projection r = p.move(path.point_at(s));
		worst = std::max(worst, std::abs(r.arc - s));
	}
	EXPECT_LT(worst, 1e-6);
	EXPECT_NEAR(p.active_arc(), path.length(), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(K, PerfectPerformer, ::testing::Values(0.0, 0.25, 0.5, 1.0, 2.0));

TEST(DragProjector, StaysOnItsBranchAtACrossing) {
	// At the figure eight's centre two branches meet; a cursor just past the
	// crossing on the other branch must not jump there.
	const MotionPath path = build(testing::figure_eight(100.0, 2.0, 2000));
	DragProjector p;
	p.set_path(&path);
	ASSERT_TRUE(p.begin(path.point_at(0.0), 24.0, 0.0).ok());
	const double half = path.length() / 2.0;
	for (int e = 1; e <= 100; ++e) {
		p.move(path.point_at(half * e / 100.0 - 1.0));
	}
	const double before = p.active_arc();
	// A point slightly off the centre towards where the path returns at 3/4.
	const Projection r = p.move(path.point_at(half + 2.0));
	EXPECT_NEAR(r.arc, half + 2.0, 1.0);
	EXPECT_GE(r.arc, before);
}

TEST(DragProjector, JitterDoesNotJumpAheadAtCusps) {
	const MotionPath path = build(testing::bounces(5, 5.0, 60));
	DragProjector p;
	p.set_path(&path);
	ASSERT_TRUE(p.begin(path.point_at(0.0), 24.0, 0.0).ok());
	std::mt19937 rng(7);
	std::normal_distribution<double> jitter(0.0, 2.0);
	double previous = 0.0;
	for (int e = 1; e <= 500; ++e) {
		const double s = path.length() * e / 500.0;
		Vec3 c = path.point_at(s);
		c.x += jitter(rng);
		c.y += jitter(rng);
		const Projection r = p.move(c);
		EXPECT_GE(r.arc, previous);
		EXPECT_LT(std::abs(r.arc - s), 30.0) << "event " << e;
		previous = r.arc;
	}
}

// Jitter ratchets the forward-only active point ahead of the cursor; the raw
// projection (within the hysteresis window behind it) is not biased so.
TEST(DragProjector, RawProjectionIsNotRatchetedByJitter) {
	const MotionPath path = build(testing::line(2000.0, 1.0, 2));
	DragProjector p;
	p.set_path(&path);
	p.set_hysteresis(12.0);
	ASSERT_TRUE(p.begin({0, 0, 0}, 24.0, 0.0).ok());
	std::mt19937 rng(3);
	std::normal_distribution<double> jitter(0.0, 2.0);
	double active_bias = 0.0;
	double raw_bias = 0.0;
	const int events = 1000;
	for (int e = 1; e <= events; ++e) {
		const double s = 1.5 * e;
		const Projection r = p.move({s + jitter(rng), jitter(rng), 0.0});
		EXPECT_LE(r.raw_arc, r.arc);
		EXPECT_GE(r.raw_arc, r.arc - 12.0 - 1e-9);
		active_bias += (r.arc - s) / events;
		raw_bias += (r.raw_arc - s) / events;
	}
	EXPECT_GT(active_bias, 0.5) << "the forward-only point runs ahead";
	EXPECT_LT(std::abs(raw_bias), 0.1 * active_bias) << "the raw projection does not: " << raw_bias;
}

// With smoothing the projector searches the smoothed points, and so does the
// raw projection: the closest point of the window on that path, never held at
// the active point because the unsmoothed path's point there is nearer.
TEST(DragProjector, RawProjectionIsTheClosestPointOfTheSmoothedPath) {
	MotionPath path;
	ASSERT_TRUE(path.build({0.0, 1.0, 2.0}, {{0, 0, 0}, {100, 100, 0}, {200, 0, 0}}, 1.0, 8.0).ok());
	const auto &pts = path.projection_points();
	const auto &arcs = path.arcs();
	const auto smoothed_at = [&](double s) {
		const std::size_t i = path.segment_at(s);
		return lerp(pts[i], pts[i + 1], (s - arcs[i]) / (arcs[i + 1] - arcs[i]));
	};
	int checked = 0;
	for (double ahead = 120.0; ahead <= 160.0; ahead += 2.5) {
		for (double back = 0.0; back <= 6.0; back += 1.0) {
			DragProjector p;
			p.set_path(&path);
			ASSERT_TRUE(p.begin(pts[100], 1.0, 100.0).ok());
			p.move(smoothed_at(ahead));
			// A cursor on the sharp path a little behind the active point.
			const Vec3 cursor = path.point_at(p.active_arc() - back);
			const Projection r = p.move(cursor);
			double best = HUGE_VAL;
			for (double s = std::max(0.0, r.arc - p.hysteresis()); s <= r.arc; s += 0.02) {
				best = std::min(best, dot(cursor - smoothed_at(s), cursor - smoothed_at(s)));
			}
			const Vec3 raw = smoothed_at(r.raw_arc);
			EXPECT_LE(dot(cursor - raw, cursor - raw), best + 1e-9)
			        << "raw arc " << r.raw_arc << " of " << r.arc << ", " << back << " back";
			++checked;
		}
	}
	EXPECT_EQ(checked, 17 * 7);
}

// A hand that turns back before the end of a path retracing itself is on the
// way back as soon as it moves back, with the cursor's direction weighed.
TEST(DragProjector, DirectionTakesAnEarlyTurnOnARetracingPath) {
	testing::Samples s;
	for (int i = 0; i <= 200; ++i) {
		const double x = i <= 100 ? i : 200 - i;
		s.times.push_back(i / 100.0);
		s.points.push_back({x, 0.0, 0.0});
	}
	const MotionPath path = build(s);
	for (const double weight : {0.0, 40.0}) {
		DragProjector p;
		p.set_path(&path);
		p.set_direction_weight(weight);
		ASSERT_TRUE(p.begin({0, 0, 0}, 24.0, 0.0).ok());
		for (int x = 1; x <= 80; ++x) {
			p.move({static_cast<double>(x), 0.0, 0.0});
		}
		// Turned back 20 px short of the end, then 30 px back.
		double arc = 0.0;
		for (int x = 79; x >= 50; --x) {
			arc = p.move({static_cast<double>(x), 0.0, 0.0}).arc;
		}
		if (weight > 0.0) {
			EXPECT_NEAR(arc, 150.0, 1.0) << "on the way back at x = 50";
		} else {
			EXPECT_NEAR(arc, 80.0, 1.0) << "without it, held where it turned";
		}
	}
}

// A direction weight turned on during a drag weighs the motion from then
// only: the drag goes on as one begun where the cursor next is, with the
// weight on. Turned on at the turn, it takes the way back sooner than a
// weight on all along, whose direction must first come round from the way out.
TEST(DragProjector, ADirectionWeightTurnedOnDuringADragWeighsTheMotionFromThen) {
	testing::Samples s;
	for (int i = 0; i <= 200; ++i) {
		const double x = i <= 100 ? i : 200 - i;
		s.times.push_back(i / 100.0);
		s.points.push_back({x, 0.0, 0.0});
	}
	const MotionPath path = build(s);
	DragProjector turned_on;
	turned_on.set_path(&path);
	ASSERT_TRUE(turned_on.begin({0, 0, 0}, 24.0, 0.0).ok());
	for (int x = 1; x <= 80; ++x) {
		turned_on.move({static_cast<double>(x), 0.0, 0.0});
	}
	ASSERT_TRUE(turned_on.set_direction_weight(40.0).ok());
	DragProjector begun;
	begun.set_path(&path);
	ASSERT_TRUE(begun.set_direction_weight(40.0).ok());
	ASSERT_TRUE(begun.begin({79, 0, 0}, 24.0, turned_on.active_arc()).ok());
	for (int x = 79; x >= 50; --x) {
		const double got = turned_on.move({static_cast<double>(x), 0.0, 0.0}).arc;
		const double want = begun.move({static_cast<double>(x), 0.0, 0.0}).arc;
		ASSERT_NEAR(got, want, 1e-9) << "cursor at x = " << x;
		if (x == 60) {
			EXPECT_GT(got, 120.0) << "on the way back by x = 60";
		}
	}
}

TEST(DragProjector, EventCostDoesNotGrowWithPathLength) {
	std::size_t scanned_short = 0;
	std::size_t scanned_long = 0;
	for (int which = 0; which < 2; ++which) {
		const int bounces = which == 0 ? 2 : 200;
		const MotionPath path = build(testing::bounces(bounces, bounces * 1.0, 60));
		DragProjector p;
		p.set_path(&path);
		ASSERT_TRUE(p.begin(path.point_at(0.0), 24.0, 0.0).ok());
		std::size_t total = 0;
		for (int e = 1; e <= 200; ++e) {
			total += p.move(path.point_at(3.0 * e)).segments_scanned;
		}
		(which == 0 ? scanned_short : scanned_long) = total;
	}
	EXPECT_LE(scanned_long, scanned_short * 2);
}

TEST(DragProjector, BruteForceAgreesOnASimplePath) {
	const MotionPath path = build(testing::line(100.0, 1.0, 2));
	DragProjector fast;
	fast.set_path(&path);
	ASSERT_TRUE(fast.begin({0, 0, 0}, 24, 0).ok());
	fast.set_k(0.0);
	testing::Eq1Reference brute(&path, 0.0);
	brute.begin(0.0);
	for (double x = 5; x <= 100; x += 5) {
		const double arc = fast.move({x, 2, 0}).arc;
		brute.move({x, 2, 0}, false);
		EXPECT_NEAR(arc, brute.arc(), 1e-9);
	}
}

// The raw projection, however long its window and however the path winds
// back through it, and however far off the origin it lies: the same point,
// bit for bit, as measuring every segment of the window (each its closest
// point between lo and the active point) and keeping the nearest, the active
// point on a tie, else the segment first along the path.
double window_scan(const MotionPath &path, Vec3 p, double arc, double hysteresis, std::size_t max_segments) {
	const auto &pts = path.projection_points();
	const auto &arcs = path.arcs();
	const double lo = std::max(0.0, arc - hysteresis);
	const std::size_t last = path.segment_at(arc);
	const std::size_t first = std::max(path.segment_at(lo), last > max_segments ? last - max_segments : 0);
	double best_arc = arc;
	const Vec3 at = path.point_at(arc);
	double best = dot(p - at, p - at);
	for (std::size_t i = first; i <= last; ++i) {
		const double span = arcs[i + 1] - arcs[i];
		if (!(span > 0.0)) {
			continue;
		}
		const Vec3 a = pts[i];
		const Vec3 d = pts[i + 1] - a;
		const double u_lo = std::clamp((lo - arcs[i]) / span, 0.0, 1.0);
		const double u_hi = std::clamp((arc - arcs[i]) / span, 0.0, 1.0);
		double u = u_lo;
		if (dot(d, d) > 0.0) {
			const double free = dot(d, p - a) / dot(d, d);
			u = std::isfinite(free) ? std::clamp(free, u_lo, 1.0) : u_lo;
		}
		u = std::min(u, u_hi);
		const Vec3 q = lerp(a, pts[i + 1], u);
		if (dot(p - q, p - q) < best) {
			best = dot(p - q, p - q);
			best_arc = arcs[i] + span * u;
		}
	}
	return best_arc;
}

TEST(DragProjector, RawProjectionIsTheWindowsClosestPointBitForBit) {
	std::mt19937 rng(11);
	std::uniform_real_distribution<double> unit(0.0, 1.0);
	int checked = 0;
	for (int trial = 0; trial < 60; ++trial) {
		// Wandering, circling and retracing paths, with holds.
		testing::Samples s;
		double x = 0.0;
		double y = 0.0;
		double heading = 0.0;
		// A plane far along z: the distances are those of the plane at 0.
		const double z = trial % 4 == 3 ? 1e10 : 0.0;
		for (int i = 0; i < 300; ++i) {
			heading += trial % 3 == 0 ? 0.2 : (trial % 3 == 1 ? (unit(rng) - 0.5) : (unit(rng) < 0.05 ? 3.1 : 0.0));
			const double step = unit(rng) < 0.1 ? 0.0 : 3.0 * unit(rng);
			x += step * std::cos(heading);
			y += step * std::sin(heading);
			s.times.push_back(i / 100.0);
			s.points.push_back({x, y, z});
		}
		const MotionPath path = build(s, 0.25 + unit(rng));
		const double hysteresis = trial % 2 == 0 ? 24.0 : 400.0;
		DragProjector p;
		p.set_path(&path);
		p.set_hysteresis(hysteresis);
		ASSERT_TRUE(p.begin(path.point_at(0.0), 1.0, 0.0).ok());
		double along = 0.0;
		for (int e = 0; e < 200; ++e) {
			along = std::clamp(along + (unit(rng) < 0.1 ? -15.0 : 4.0) * unit(rng), 0.0, path.length());
			const Vec3 on = path.point_at(along);
			const Vec3 cursor{on.x + 6.0 * (unit(rng) - 0.5), on.y + 6.0 * (unit(rng) - 0.5), z};
			const Projection r = p.move(cursor);
			// 256: the window kRawSegments caps in the header.
			const double expected = window_scan(path, cursor, r.arc, hysteresis, 256);
			ASSERT_EQ(std::memcmp(&r.raw_arc, &expected, sizeof(double)), 0)
			        << "trial " << trial << " event " << e << ": " << r.raw_arc << " vs " << expected;
			EXPECT_EQ(r.raw_time, path.time_at(expected));
			// The same, asked for afterwards.
			const double later = p.raw_arc(cursor, r.arc);
			ASSERT_EQ(std::memcmp(&later, &expected, sizeof(double)), 0) << "trial " << trial << " event " << e;
			++checked;
		}
	}
	EXPECT_EQ(checked, 60 * 200);
}

// Where the path comes back over itself within the window, two points of it
// are exactly as near the cursor: the raw projection takes the one first
// along the path, as a scan from the window's start would.
TEST(DragProjector, RawProjectionTieGoesToThePointFirstAlongThePath) {
	testing::Samples s;
	for (int i = 0; i <= 100; ++i) {
		s.times.push_back(i / 100.0);
		s.points.push_back({static_cast<double>(i <= 50 ? i : 100 - i), 0.0, 0.0});
	}
	const MotionPath path = build(s);
	DragProjector p;
	p.set_path(&path);
	p.set_hysteresis(100.0);
	ASSERT_TRUE(p.begin({0, 0, 0}, 1.0, 0.0).ok());
	for (int arc = 1; arc <= 80; ++arc) {
		p.move(path.point_at(arc));
	}
	ASSERT_NEAR(p.active_arc(), 80.0, 1e-9) << "on the way back, at x = 20";
	const Projection r = p.move({30.0, 1.0, 0.0});
	EXPECT_EQ(r.arc, 80.0);
	EXPECT_EQ(r.raw_arc, 30.0) << "x = 30 on the way out, not on the way back (70)";
}

// advance is move without the raw projection: the same active point, and
// the raw projection left at it.
TEST(DragProjector, AdvanceIsMoveWithoutTheRawProjection) {
	const MotionPath path = build(testing::figure_eight(200.0, 2.0, 400));
	DragProjector moving;
	DragProjector advancing;
	moving.set_path(&path);
	advancing.set_path(&path);
	ASSERT_TRUE(moving.begin(path.point_at(0.0), 1.0, 0.0).ok());
	ASSERT_TRUE(advancing.begin(path.point_at(0.0), 1.0, 0.0).ok());
	std::mt19937 rng(5);
	std::normal_distribution<double> jitter(0.0, 3.0);
	bool raw_differed = false;
	for (int e = 1; e <= 300; ++e) {
		const Vec3 on = path.point_at(4.0 * e);
		const Vec3 cursor{on.x + jitter(rng), on.y + jitter(rng), 0.0};
		const Projection m = moving.move(cursor);
		const Projection a = advancing.advance(cursor);
		ASSERT_EQ(m.arc, a.arc) << e;
		ASSERT_EQ(m.time, a.time) << e;
		ASSERT_EQ(m.segment, a.segment) << e;
		EXPECT_EQ(a.raw_arc, a.arc);
		EXPECT_EQ(a.raw_time, a.time);
		raw_differed = raw_differed || m.raw_arc != m.arc;
	}
	EXPECT_TRUE(raw_differed) << "the jitter never put the raw projection behind";
}

TEST(DragProjector, IgnoresNonFiniteCursor) {
	const MotionPath path = build(testing::line(100.0, 1.0, 2));
	DragProjector p;
	p.set_path(&path);
	ASSERT_TRUE(p.begin({0, 0, 0}, 24, 0).ok());
	p.move({30, 0, 0});
	const Projection r = p.move({std::nan(""), 0, 0});
	EXPECT_FALSE(r.moved);
	EXPECT_NEAR(r.arc, 30.0, 1e-9);
}

} // namespace
} // namespace dragimation
