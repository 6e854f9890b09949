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
	EXPECT_TRUE(p.begin(cursors[0], 24.0, 0.0));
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
	// Too many cells: the live arcs stand.
	std::vector<Vec3> many(kMaxFitCells / 10, Vec3{1.0, 0.0, 0.0});
	std::vector<double> many_live(many.size(), 1.0);
	many[0] = {0, 0, 0};
	many_live[0] = 0.0;
	EXPECT_EQ(fit_arcs(path, many, many_live, 96.0), many_live);
}

} // namespace
} // namespace dragimation
