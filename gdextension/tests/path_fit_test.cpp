#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/drag_projector.h"
#include "core/path_fit.h"
#include "test_paths.h"

namespace dragimation {
namespace {

// Out along y = 0 and back along y = 4, turning at x = 100.
MotionPath hairpin() {
	testing::Samples s;
	for (int i = 0; i <= 100; ++i) {
		s.times.push_back(i / 100.0);
		s.points.push_back({static_cast<double>(i), 0.0, 0.0});
	}
	for (int i = 1; i <= 100; ++i) {
		s.times.push_back(1.0 + i / 100.0);
		s.points.push_back({static_cast<double>(100 - i), 4.0, 0.0});
	}
	MotionPath path;
	EXPECT_TRUE(path.build(s.times, s.points, 1.0, 0.0).ok());
	return path;
}

// Runs the live projector over cursors and returns its arcs.
std::vector<double> live_arcs(const MotionPath &path, const std::vector<Vec3> &cursors) {
	DragProjector p;
	p.set_path(&path);
	EXPECT_TRUE(p.begin(cursors[0], 24.0, 0.0).ok());
	std::vector<double> arcs{p.active_arc()};
	for (std::size_t i = 1; i < cursors.size(); ++i) {
		arcs.push_back(p.move(cursors[i]).arc);
	}
	return arcs;
}

TEST(PathFit, PerfectCursorIsReproduced) {
	const MotionPath path = hairpin();
	std::vector<Vec3> cursors;
	for (int e = 0; e <= 400; ++e) {
		cursors.push_back(path.point_at(path.length() * e / 400.0));
	}
	const std::vector<double> fitted = fit_arcs(path, cursors, live_arcs(path, cursors), 96.0);
	ASSERT_EQ(fitted.size(), cursors.size());
	for (int e = 0; e <= 400; ++e) {
		EXPECT_NEAR(fitted[e], path.length() * e / 400.0, 1e-6) << "event " << e;
	}
}

// A hand that turns back 12 px short of the hairpin's end: the live
// projection stays on the way out until the hand has come well back; the
// fit puts the turn where the hand turned.
TEST(PathFit, AHandTurningShortIsOnTheWayBackWhereItTurned) {
	const MotionPath path = hairpin();
	std::vector<Vec3> cursors;
	for (int x = 0; x <= 88; ++x) {
		cursors.push_back({static_cast<double>(x), 0.0, 0.0});
	}
	for (int x = 87; x >= 0; --x) {
		cursors.push_back({static_cast<double>(x), 4.0, 0.0});
	}
	const std::vector<double> live = live_arcs(path, cursors);
	const std::vector<double> fitted = fit_arcs(path, cursors, live, 96.0);
	// The first event after the turn, at x = 87 on the way back: the way out
	// (100), the step up (sqrt 17) and 12 back.
	const std::size_t after_turn = 89;
	EXPECT_LT(live[after_turn], 100.0) << "live, still on the way out";
	EXPECT_NEAR(fitted[after_turn], 100.0 + std::sqrt(17.0) + 12.0, 0.5);
	for (std::size_t i = 1; i < fitted.size(); ++i) {
		EXPECT_GE(fitted[i], fitted[i - 1] - 1.0) << "event " << i;
	}
}

TEST(PathFit, BadInputLeavesTheLiveArcs) {
	const MotionPath path = hairpin();
	const std::vector<Vec3> cursors{{0, 0, 0}, {5, 0, 0}};
	const std::vector<double> live{0.0, 5.0};
	EXPECT_EQ(fit_arcs(path, cursors, {0.0}, 96.0), std::vector<double>{0.0});
	EXPECT_EQ(fit_arcs(path, {{0, 0, 0}, {NAN, 0, 0}}, live, 96.0), live);
	EXPECT_EQ(fit_arcs(path, cursors, live, -1.0), live);
	EXPECT_TRUE(fit_arcs(path, {}, {}, 96.0).empty());
	const MotionPath none;
	EXPECT_EQ(fit_arcs(none, cursors, live, 96.0), live) << "no path to fit to";
	// Too many cells: the live arcs stand.
	std::vector<Vec3> many(kMaxFitCells / 10, Vec3{1.0, 0.0, 0.0});
	std::vector<double> many_live(many.size(), 1.0);
	many[0] = {0, 0, 0};
	many_live[0] = 0.0;
	EXPECT_EQ(fit_arcs(path, many, many_live, 96.0), many_live);
}

// An event nearest the path's first sample is refined onto the first segment
// like any other onto the segments beside its sample.
TEST(PathFit, EventsNearTheStartAreRefinedOntoTheFirstSegment) {
	MotionPath path;
	ASSERT_TRUE(path.build({0.0, 1.0}, {{0, 0, 0}, {100, 0, 0}}, 10.0, 0.0).ok());
	const std::vector<Vec3> cursors{{0, 0, 0}, {2, 1, 0}, {3, -1, 0}, {4, 0, 0}};
	const std::vector<double> out = fit_arcs(path, cursors, {0.0, 2.0, 3.0, 4.0}, 24.0);
	ASSERT_EQ(out.size(), 4u);
	EXPECT_NEAR(out[1], 2.0, 1e-9);
	EXPECT_NEAR(out[2], 3.0, 1e-9);
	EXPECT_NEAR(out[3], 4.0, 1e-9);
}

// The band bounds the assignment: an event whose band holds only the first
// sample is fitted beside it, however near the cursor is to the next one.
TEST(PathFit, AnEventIsAssignedWithinItsBand) {
	MotionPath path;
	ASSERT_TRUE(path.build({0.0, 1.0}, {{0, 0, 0}, {100, 0, 0}}, 10.0, 0.0).ok());
	const std::vector<double> out = fit_arcs(path, {{0, 0, 0}, {15, 0, 0}}, {0.0, 0.5}, 1.0);
	ASSERT_EQ(out.size(), 2u);
	EXPECT_NEAR(out[1], 10.0, 1e-9) << "the first segment's end, the sample beyond the band not taken";
	EXPECT_NEAR(fit_arcs(path, {{0, 0, 0}, {15, 0, 0}}, {0.0, 0.5}, 10.0)[1], 15.0, 1e-9) << "a wider band takes it";
}

// A live arc past the path's end (or before its start) by more than the band
// has no sample in its band: it is fitted to the end it lies beyond.
TEST(PathFit, ALiveArcBeyondTheEndsIsFittedToTheEnd) {
	const MotionPath path = hairpin();
	const std::vector<Vec3> cursors{{0, 0, 0}, {50, 0, 0}, {0, 4, 0}};
	const std::vector<double> out = fit_arcs(path, cursors, {0.0, 50.0, path.length() + 100.0}, 24.0);
	ASSERT_EQ(out.size(), 3u);
	EXPECT_NEAR(out[1], 50.0, 1e-9);
	EXPECT_NEAR(out[2], path.length(), 1e-9);
	const std::vector<double> before = fit_arcs(path, {{0, 0, 0}, {0, 0, 0}}, {0.0, -100.0}, 24.0);
	ASSERT_EQ(before.size(), 2u);
	EXPECT_NEAR(before[1], 0.0, 1e-9);
}

// Down to a sharp tip at (100, 100) and up again, one sample a pixel of arc.
MotionPath vee(double sigma) {
	testing::Samples s;
	for (int i = 0; i <= 200; ++i) {
		s.times.push_back(i / 200.0);
		s.points.push_back({static_cast<double>(i), 100.0 - std::abs(100.0 - i), 0.0});
	}
	MotionPath path;
	EXPECT_TRUE(path.build(s.times, s.points, 1.0, sigma).ok());
	return path;
}

// A hand that rounds the tip off as the path smoothed by 16 px does: matched
// to the rounded copy it is timed where it rounds the tip; matched to the
// path alone it is not (where the hand's mean offset is within kOnPath of
// the path the two agree).
TEST(PathFit, ARoundedCornerIsTimedOnTheRoundedCopy) {
	const MotionPath path = vee(0.0);
	const MotionPath rounded = vee(16.0);
	ASSERT_EQ(rounded.size(), path.size());
	std::vector<Vec3> cursors;
	std::vector<double> truth;
	for (std::size_t j = 0; j < path.size(); ++j) {
		cursors.push_back(rounded.projection_points()[j]);
		truth.push_back(path.arcs()[j]);
	}
	const std::vector<double> live = live_arcs(path, cursors);
	const std::vector<double> with = fit_arcs(path, cursors, live, 96.0, rounded.projection_points());
	const std::vector<double> without = fit_arcs(path, cursors, live, 96.0);
	ASSERT_EQ(with.size(), cursors.size());
	// Around the tip (the key there) the rounded match is exact, the path's is
	// off by the cut; elsewhere the rounded copy never makes the fit worse.
	const double tip = 100.0 * std::sqrt(2.0);
	double worst_tip_with = 0.0;
	double worst_tip_without = 0.0;
	for (std::size_t j = 1; j < cursors.size(); ++j) {
		if (std::abs(truth[j] - tip) <= 6.0) {
			worst_tip_with = std::max(worst_tip_with, std::abs(with[j] - truth[j]));
			worst_tip_without = std::max(worst_tip_without, std::abs(without[j] - truth[j]));
		}
		EXPECT_LE(std::abs(with[j] - truth[j]), std::abs(without[j] - truth[j]) + 1e-9) << "event " << j;
	}
	EXPECT_LT(worst_tip_with, 0.5);
	EXPECT_GT(worst_tip_without, 5.0);
}

// A hand shaking by 1.5 px (sigma) is often over kOnPath off the path at one
// event, but its mean offset is not: the rounded copy does not change its fit.
TEST(PathFit, AShakenHandNearThePathIgnoresTheRoundedCopy) {
	const MotionPath path = vee(0.0);
	const MotionPath rounded = vee(16.0);
	std::mt19937 rng(7);
	std::normal_distribution<double> shake(0.0, 1.5);
	std::vector<Vec3> cursors;
	for (std::size_t j = 0; j < path.size(); ++j) {
		const Vec3 p = path.points()[j];
		cursors.push_back({p.x + (j > 0 ? shake(rng) : 0.0), p.y + (j > 0 ? shake(rng) : 0.0), 0.0});
	}
	const std::vector<double> live = live_arcs(path, cursors);
	const std::vector<double> with = fit_arcs(path, cursors, live, 96.0, rounded.projection_points());
	const std::vector<double> without = fit_arcs(path, cursors, live, 96.0);
	ASSERT_EQ(with.size(), without.size());
	for (std::size_t j = 0; j < with.size(); ++j) {
		EXPECT_DOUBLE_EQ(with[j], without[j]) << "event " << j;
	}
}

} // namespace
} // namespace dragimation
