// Hostile input to the core: NaN, infinities and absurd settings are refused
// or answered with NaN, never read out of bounds, clamped or turned into 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <iterator>
#include <limits>
#include <vector>

#include "core/drag_projector.h"
#include "core/key_retimer.h"
#include "core/motion_path.h"
#include "core/path_fit.h"
#include "core/path_fit_trend.h"
#include "core/time_map.h"
#include "test_paths.h"

namespace dragimation {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(InputValidation, TimeMapAnswersNaNWithNaN) {
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0, 2.0}, {0.0, 0.5, 3.0}).ok());
	EXPECT_TRUE(std::isnan(m.source_at(kNaN)));
	EXPECT_TRUE(std::isnan(m.playback_at(kNaN)));
	EXPECT_TRUE(std::isnan(m.rate_at(kNaN)));
	EXPECT_EQ(m.source_at(kInf), kInf);
	EXPECT_EQ(m.playback_at(-kInf), -kInf);
}

TEST(InputValidation, MotionPathAnswersNaNWithNaN) {
	const auto s = testing::line(100.0, 2.0, 5);
	MotionPath path;
	ASSERT_TRUE(path.build(s.times, s.points, 1.0, 0.0).ok());
	EXPECT_TRUE(std::isnan(path.arc_at_time(kNaN)));
	EXPECT_TRUE(std::isnan(path.time_at(kNaN)));
	EXPECT_TRUE(std::isnan(path.point_at(kNaN).x));
	EXPECT_EQ(path.arc_at_time(kInf), 100.0);
}

TEST(InputValidation, ActingSpeedOutsideItsRangeIsRefused) {
	for (double speed : {1e308, kInf, kNaN, 0.0, -1.0, 1e-300, 0.009, 100.5}) {
		TimeMap m;
		ASSERT_TRUE(m.add(0.0, 0.0).ok());
		ASSERT_TRUE(m.add(1.0, 1.0).ok());
		EXPECT_EQ(m.finalize(0.0, 1.0, speed).code, Code::invalid_argument) << speed;
		EXPECT_FALSE(m.finalized());
	}
	TimeMap m;
	ASSERT_TRUE(m.add(0.0, 0.0).ok());
	ASSERT_TRUE(m.add(1.0, 1.0).ok());
	EXPECT_TRUE(m.finalize(0.0, 1.0, 100.0).ok());
	TimeMap slowest;
	ASSERT_TRUE(slowest.add(0.0, 0.0).ok());
	ASSERT_TRUE(slowest.add(1.0, 1.0).ok());
	EXPECT_TRUE(slowest.finalize(0.0, 1.0, TimeMap::kMinActingSpeed).ok()) << "0.01 is in the range";
}

// The first two playback times are checked like the others: scaled by the
// acting speed, 1e-14 s apart round to one time at 1000 s.
TEST(InputValidation, TheFirstTwoPlaybackTimesMustStayApartOnceScaled) {
	TimeMap m;
	ASSERT_TRUE(m.add(1000.0, 5.0).ok());
	ASSERT_TRUE(m.add(1000.0, 5.0 + 1e-14).ok());
	EXPECT_EQ(m.finalize(1000.0, 1000.0, TimeMap::kMinActingSpeed).code, Code::not_monotonic);
	EXPECT_FALSE(m.finalized());
}

TEST(InputValidation, OverflowingPlaybackIsRefused) {
	TimeMap m;
	ASSERT_TRUE(m.add(0.0, -1e307).ok());
	ASSERT_TRUE(m.add(1.0, 1e307 * 17).ok());
	EXPECT_EQ(m.finalize(0.0, 1.0, 100.0).code, Code::not_finite);
	EXPECT_FALSE(m.finalized());
}

TEST(InputValidation, KOutsideItsRangeIsRefusedAndKept) {
	DragProjector p;
	ASSERT_TRUE(p.set_k(2.0).ok());
	for (double k : {kInf, -kInf, kNaN, -0.1, 1000.5, 1e308}) {
		EXPECT_EQ(p.set_k(k).code, Code::invalid_argument) << k;
		EXPECT_EQ(p.k(), 2.0) << "a refused k leaves the previous one";
	}
	EXPECT_TRUE(p.set_k(0.0).ok());
	EXPECT_TRUE(p.set_k(1000.0).ok());
}

TEST(InputValidation, BeginRefusesNonFiniteRadiusPressOrArc) {
	const auto s = testing::line(100.0, 1.0, 2);
	MotionPath path;
	ASSERT_TRUE(path.build(s.times, s.points, 1.0, 0.0).ok());
	DragProjector p;
	p.set_path(&path);
	// A NaN radius used to start a drag anywhere (length > NaN is false).
	EXPECT_EQ(p.begin({500, 500, 0}, kNaN, 0.0).code, Code::invalid_argument);
	EXPECT_EQ(p.begin({0, 0, 0}, kNaN, 0.0).code, Code::invalid_argument);
	EXPECT_EQ(p.begin({0, 0, 0}, -1.0, 0.0).code, Code::invalid_argument);
	EXPECT_EQ(p.begin({0, 0, 0}, kInf, 0.0).message, "the proximity radius must be a finite number, 0 or more");
	EXPECT_EQ(p.begin({kNaN, 0, 0}, 24.0, 0.0).message, "the press is not a finite point");
	EXPECT_EQ(p.begin({0, 0, 0}, 24.0, path.arc_at_time(kNaN)).code, Code::invalid_argument);
	EXPECT_FALSE(p.active());
	EXPECT_TRUE(p.begin({0, 0, 0}, 24.0, 0.0).ok());
	EXPECT_EQ(p.begin({0, 300, 0}, 24.0, 0.0).code, Code::not_near);
	EXPECT_FALSE(p.active()) << "a refused press ends the drag before it";
}

TEST(InputValidation, BeginAtTimeRefusesATimeThatIsNotFinite) {
	const auto s = testing::line(100.0, 1.0, 2);
	MotionPath path;
	ASSERT_TRUE(path.build(s.times, s.points, 1.0, 0.0).ok());
	DragProjector p;
	EXPECT_EQ(p.begin_at_time({0, 0, 0}, 24.0, 0.0).code, Code::no_path);
	p.set_path(&path);
	// The path clamps an infinite time to its end: it must not get that far.
	for (double t : {kInf, -kInf, kNaN}) {
		const Status refused = p.begin_at_time({100, 0, 0}, 24.0, t);
		EXPECT_EQ(refused.code, Code::invalid_argument) << t;
		EXPECT_EQ(refused.message, "the start time is not a finite number") << t;
	}
	// A bad press is named before a bad time, as begin names it.
	EXPECT_EQ(p.begin_at_time({kNaN, 0, 0}, 24.0, kNaN).message, "the press is not a finite point");
	EXPECT_EQ(p.begin_at_time({0, 0, 0}, 24.0, 0.5).code, Code::not_near);
	ASSERT_TRUE(p.begin_at_time({50, 3, 0}, 24.0, 0.5).ok());
	EXPECT_DOUBLE_EQ(p.active_arc(), path.arc_at_time(0.5));
	EXPECT_TRUE(p.active());
}

TEST(InputValidation, ASavedMapIsRefusedAsBadDataAndLeavesTheMap) {
	TimeMap m;
	ASSERT_TRUE(m.assign_saved({0.0, 1.0}, {0.0, 2.0}).ok());
	const struct {
		std::vector<double> source, playback;
		const char *says;
	} bad[] = {
	        {{0.0, kNaN}, {0.0, 1.0}, "time map \"source\" entry 1 is not a finite number with room in a 32-bit float"},
	        {{0.0, 3.5e38}, {0.0, 1.0}, "time map \"source\" entry 1 is not a finite number with room in a 32-bit float"},
	        {{0.0, 1.0}, {-kInf, 1.0}, "time map \"playback\" entry 0 is not a finite number"},
	        {{0.0, 1.0}, {0.0, 1e300}, "time map \"playback\" entry 1 is not a finite number"},
	        {{0.0, 1.0}, {-6.0, 1.0}, "time map \"playback\" entry 0 is negative (a key there would never play)"},
	        {{0.0, 1.0}, {0.0, 0.0}, "playback times do not strictly increase at tuple 1"},
	        {{1.0, 0.0}, {0.0, 1.0}, "source times decrease at tuple 1"},
	        {{0.0, 1.0, 2.0}, {0.0, 1.0}, "source and playback differ in length"},
	        {{}, {}, "a time map needs at least one tuple"},
	};
	for (const auto &b : bad) {
		const Status refused = m.assign_saved(b.source, b.playback);
		EXPECT_EQ(refused.code, Code::invalid_data) << b.says;
		EXPECT_EQ(refused.message.rfind(b.says, 0), 0u) << refused.message;
		EXPECT_EQ(m.playback(), (std::vector<double>{0.0, 2.0})) << "a refused file keeps the old map";
	}
	EXPECT_TRUE(m.assign_saved({0.0, 3.4e38}, {0.0, 3.4e38}).ok()) << "room in a float is enough";
	EXPECT_TRUE(m.assign_saved({-static_cast<double>(FLT_MAX), 0.0}, {0.0, static_cast<double>(FLT_MAX)}).ok())
	        << "the largest float is a float";
}

TEST(InputValidation, FitRoundingIsALengthUpTo1e6) {
	for (double pixels : {kNaN, -kInf, kInf, -0.5, 1e6 + 1.0}) {
		const Status refused = check_fit_rounding(pixels);
		EXPECT_EQ(refused.code, Code::invalid_argument) << pixels;
		EXPECT_EQ(refused.message, "the fit rounding must be a length from 0 to 1e6") << pixels;
	}
	for (double pixels : {0.0, 16.0, 1e6}) {
		EXPECT_TRUE(check_fit_rounding(pixels).ok()) << pixels;
	}
}

TEST(InputValidation, ScaleHandlesRefusesMismatchedSizes) {
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0}, {0.0, 2.0}).ok());
	std::vector<double> in{-0.1, -0.2};
	std::vector<double> out{0.1};
	EXPECT_EQ(scale_handles(m, {0.0, 1.0}, {0.0, 2.0}, &in, &out).code, Code::invalid_argument);
	EXPECT_EQ(scale_handles(m, {0.0, 1.0}, {0.0}, &in, nullptr).code, Code::invalid_argument);
	EXPECT_EQ(in, (std::vector<double>{-0.1, -0.2})) << "nothing scaled on refusal";
	EXPECT_TRUE(scale_handles(m, {0.0, 1.0}, {0.0, 2.0}, &in, nullptr).ok());
	EXPECT_DOUBLE_EQ(in[1], -0.4);
}

TEST(InputValidation, KeysThatCannotBeKeptApartAreRefused) {
	// Near 1e20 s a double cannot tell t from t + 0.1 ms: refuse, never merge.
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 2.0}, {1e20, 1e20 + 65536.0}).ok());
	std::vector<double> out{42.0};
	EXPECT_EQ(retime_keys(m, {0.5, 0.5000001}, RetimeOptions{}, &out).code, Code::not_monotonic);
	EXPECT_EQ(out, std::vector<double>{42.0});
}

// The smoothing is a kernel of standard deviation sigma: on a straight line
// it changes nothing inside, and at a cusp it lifts the floor point about as
// a Gaussian would (the old direct Gaussian lifted it 3.9 px at sigma 8).
TEST(InputValidation, SmoothingKeepsALineAndRoundsACusp) {
	const auto line = testing::line(400.0, 1.0, 2);
	MotionPath straight;
	ASSERT_TRUE(straight.build(line.times, line.points, 1.0, 8.0).ok());
	for (std::size_t i = 0; i < straight.size(); ++i) {
		EXPECT_NEAR(straight.projection_points()[i].x, straight.points()[i].x, 1e-9);
		EXPECT_NEAR(straight.projection_points()[i].y, 0.0, 1e-9);
	}
	// A V with its tip at (100, 100): a Gaussian of sigma 8 over arc length
	// lifts the tip by 8 * sqrt(2/pi) * sin(45 deg) = 4.51 px.
	MotionPath v;
	ASSERT_TRUE(v.build({0.0, 1.0, 2.0}, {{0, 0, 0}, {100, 100, 0}, {200, 0, 0}}, 1.0, 8.0).ok());
	double top = 0.0;
	for (const Vec3 &p : v.projection_points()) {
		top = std::max(top, p.y);
	}
	EXPECT_NEAR(100.0 - top, 4.51, 0.6);
}

// A sigma far beyond the path's length smooths (the window is bounded by the
// ends) and keeps the ends; tools/dev bench measures that it costs about what
// a small sigma does (the direct Gaussian took 2400 times as long).
TEST(InputValidation, HugeSigmaSmoothsWithinTheEnds) {
	const auto s = testing::bounces(40, 10.0, 400);
	MotionPath huge;
	ASSERT_TRUE(huge.build(s.times, s.points, 0.25, 1e9).ok());
	ASSERT_GT(huge.size(), 50000u);
	EXPECT_EQ(huge.projection_points().front().x, huge.points().front().x) << "ends stay";
	EXPECT_EQ(huge.projection_points().back().y, huge.points().back().y);
	for (const Vec3 &p : huge.projection_points()) {
		ASSERT_TRUE(is_finite(p));
		ASSERT_LE(p.y, 300.0 + 1e-9) << "a mean of the path's points stays within its extent";
		ASSERT_GE(p.y, 150.0 - 1e-9);
	}
}

// Each setting's own ends are settings; a hair beyond them is refused and
// leaves the setting as it was.
TEST(InputValidation, ProjectorSettingsTakeTheirEndsAndRefuseBeyond) {
	DragProjector p;
	ASSERT_TRUE(p.set_hysteresis(5.0).ok());
	ASSERT_TRUE(p.set_direction_weight(5.0).ok());
	for (double bad : {-1e-9, DragProjector::kMaxLength * (1.0 + 1e-12), kNaN}) {
		EXPECT_EQ(p.set_hysteresis(bad).code, Code::invalid_argument) << bad;
		EXPECT_EQ(p.set_direction_weight(bad).code, Code::invalid_argument) << bad;
	}
	EXPECT_EQ(p.hysteresis(), 5.0);
	EXPECT_EQ(p.direction_weight(), 5.0);
	for (double end : {0.0, DragProjector::kMaxLength}) {
		EXPECT_TRUE(p.set_hysteresis(end).ok()) << end;
		EXPECT_EQ(p.hysteresis(), end);
		EXPECT_TRUE(p.set_direction_weight(end).ok()) << end;
		EXPECT_EQ(p.direction_weight(), end);
	}
	EXPECT_EQ(p.set_k(-1e-9).code, Code::invalid_argument);
	EXPECT_EQ(p.set_k(DragProjector::kMaxK * (1.0 + 1e-12)).code, Code::invalid_argument);
}

// The smallest path there is (two samples: one straight segment) is dragged.
TEST(InputValidation, APathOfTwoSamplesIsDragged) {
	MotionPath path;
	ASSERT_TRUE(path.build({0.0, 1.0}, {{0, 0, 0}, {100, 0, 0}}, 1000.0, 0.0).ok());
	ASSERT_EQ(path.size(), 2u);
	DragProjector p;
	p.set_path(&path);
	ASSERT_TRUE(p.begin({30, 2, 0}, 5.0, 30.0).ok());
	const Projection r = p.move({60, 1, 0});
	EXPECT_TRUE(r.moved);
	EXPECT_NEAR(r.arc, 60.0, 1e-9);
	EXPECT_NEAR(r.time, 0.6, 1e-12);
}

// Before a drag begins and after it ends a move changes nothing.
TEST(InputValidation, AMoveOutsideADragMovesNothing) {
	const auto s = testing::line(100.0, 1.0, 2);
	MotionPath path;
	ASSERT_TRUE(path.build(s.times, s.points, 1.0, 0.0).ok());
	DragProjector p;
	p.set_path(&path);
	const Projection before = p.move({50, 0, 0});
	EXPECT_FALSE(before.moved);
	EXPECT_EQ(before.arc, 0.0);
	ASSERT_TRUE(p.begin({20, 0, 0}, 5.0, 20.0).ok());
	EXPECT_NEAR(p.move({40, 0, 0}).arc, 40.0, 1e-9);
	p.end();
	const Projection after = p.move({80, 0, 0});
	EXPECT_FALSE(after.moved);
	EXPECT_NEAR(after.arc, 40.0, 1e-9);
	EXPECT_NEAR(after.time, 0.4, 1e-12);
	EXPECT_EQ(after.raw_arc, after.arc);
	EXPECT_NEAR(p.active_arc(), 40.0, 1e-9);
}

// The smallest path too: the time reported is the active arc's.
TEST(InputValidation, AMoveOutsideADragOnAPathOfTwoSamplesKeepsItsTime) {
	MotionPath path;
	ASSERT_TRUE(path.build({0.0, 1.0}, {{0, 0, 0}, {100, 0, 0}}, 1000.0, 0.0).ok());
	ASSERT_EQ(path.size(), 2u);
	DragProjector p;
	p.set_path(&path);
	ASSERT_TRUE(p.begin({30, 0, 0}, 5.0, 30.0).ok());
	EXPECT_NEAR(p.move({40, 0, 0}).time, 0.4, 1e-12);
	p.end();
	const Projection after = p.move({80, 0, 0});
	EXPECT_FALSE(after.moved);
	EXPECT_NEAR(after.arc, 40.0, 1e-9);
	EXPECT_NEAR(after.time, 0.4, 1e-12);
	EXPECT_EQ(after.raw_time, after.time);
}

// A cursor that is not a finite point leaves no trace in the drag, not even in
// the direction a weight turned on during the drag starts from: what follows
// goes as it would have without it. The path is a square wave the cursor
// crosses along y = 0, which only the branch choice follows (the slide alone
// stops at the foot of each rise).
TEST(InputValidation, ACursorThatIsNotFiniteLeavesNoTrace) {
	std::vector<double> times;
	std::vector<Vec3> points;
	const Vec3 corners[] = {
	        {0, 0, 0}, {10, 0, 0}, {10, 30, 0}, {20, 30, 0}, {20, 0, 0}, {30, 0, 0}, {30, 30, 0}, {40, 30, 0}, {40, 0, 0}, {50, 0, 0}};
	for (std::size_t i = 0; i < std::size(corners); ++i) {
		times.push_back(static_cast<double>(i));
		points.push_back(corners[i]);
	}
	MotionPath path;
	ASSERT_TRUE(path.build(times, points, 1.0, 0.0).ok());
	for (const Vec3 bad : {Vec3{kNaN, 0, 0}, Vec3{0, kInf, 0}}) {
		DragProjector clean;
		DragProjector hit;
		for (DragProjector *p : {&clean, &hit}) {
			p->set_path(&path);
			ASSERT_TRUE(p->set_k(0.1).ok());
			ASSERT_TRUE(p->begin({0, 0, 0}, 1.0, 0.0).ok());
			p->move({2, 0, 0});
			ASSERT_TRUE(p->set_direction_weight(1.0).ok());
		}
		const Projection refused = hit.move(bad);
		EXPECT_FALSE(refused.moved);
		EXPECT_EQ(refused.arc, clean.active_arc());
		for (int x = 3; x <= 50; ++x) {
			const Projection want = clean.move({static_cast<double>(x), 0, 0});
			const Projection got = hit.move({static_cast<double>(x), 0, 0});
			ASSERT_EQ(got.arc, want.arc) << "cursor at x = " << x << " after a cursor at " << bad.x << ", " << bad.y;
			ASSERT_EQ(got.time, want.time);
		}
		EXPECT_NEAR(clean.active_arc(), path.length(), 1e-9) << "the drag crossed every rise";
	}
}

TEST(InputValidation, RetimeOptionsOutsideTheirRangeAreRefused) {
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0}, {0.0, 2.0}).ok());
	const auto refused = [&](RetimeOptions o) {
		std::vector<double> out{42.0};
		const Status s = retime_keys(m, {0.0, 0.5}, o, &out);
		return s.code == Code::invalid_argument && out == std::vector<double>{42.0};
	};
	for (double bad : {0.0, -1e-9, kNaN, kInf}) {
		RetimeOptions o;
		o.min_separation = bad;
		EXPECT_TRUE(refused(o)) << "min_separation " << bad;
	}
	for (double bad : {-1e-9, -0.5, kNaN, kInf}) {
		RetimeOptions o;
		o.relative_separation = bad;
		EXPECT_TRUE(refused(o)) << "relative_separation " << bad;
		RetimeOptions snap;
		snap.snap_step = bad;
		EXPECT_TRUE(refused(snap)) << "snap_step " << bad;
	}
	RetimeOptions zero;
	zero.relative_separation = 0.0;
	zero.snap_step = 0.0;
	std::vector<double> out;
	EXPECT_TRUE(retime_keys(m, {0.0, 0.5}, zero, &out).ok());
}

// A map handed over whole: a number that is not one in either list is refused.
TEST(InputValidation, AFinalizedMapWithANumberThatIsNotOneIsRefused) {
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0}, {0.0, 2.0}).ok());
	EXPECT_EQ(m.assign_finalized({0.0, kNaN}, {0.0, 2.0}).code, Code::not_finite);
	EXPECT_EQ(m.assign_finalized({0.0, 1.0}, {0.0, kInf}).code, Code::not_finite);
	EXPECT_EQ(m.assign_finalized({-kInf, 1.0}, {0.0, 2.0}).code, Code::not_finite);
	EXPECT_EQ(m.playback(), (std::vector<double>{0.0, 2.0})) << "the map before stays";
}

TEST(InputValidation, ASavedMapWithAnyNegativePlaybackIsRefused) {
	TimeMap m;
	for (double p : {-0.5, -1e-9}) {
		const Status s = m.assign_saved({0.0, 1.0}, {p, 1.0});
		EXPECT_EQ(s.code, Code::invalid_data) << p;
	}
	EXPECT_TRUE(m.assign_saved({0.0, 1.0}, {0.0, 1.0}).ok());
}

// A live arc that is not a number leaves the live arcs; two events (the
// press and one move) are fitted like any others.
TEST(InputValidation, FitTakesTwoEventsAndRefusesLiveArcsThatAreNotNumbers) {
	const auto s = testing::line(100.0, 1.0, 2);
	MotionPath path;
	ASSERT_TRUE(path.build(s.times, s.points, 1.0, 0.0).ok());
	const std::vector<Vec3> cursors{{0, 0, 0}, {30, 1, 0}, {50, 1, 0}};
	for (double bad : {kNaN, kInf, -kInf}) {
		const std::vector<double> live{0.0, bad, 50.0};
		const std::vector<double> out = fit_arcs(path, cursors, live, 96.0);
		ASSERT_EQ(out.size(), live.size());
		EXPECT_EQ(out[0], 0.0);
		EXPECT_TRUE(out[1] == bad || (std::isnan(bad) && std::isnan(out[1]))) << bad;
		EXPECT_EQ(out[2], 50.0);
	}
	const std::vector<double> two = fit_arcs(path, {{0, 0, 0}, {30, 1, 0}}, {0.0, 20.0}, 96.0);
	ASSERT_EQ(two.size(), 2u);
	EXPECT_EQ(two[0], 0.0);
	EXPECT_NEAR(two[1], 30.0, 1e-9) << "fitted to the cursor, not the live 20";
}

// The first value is checked like every other: named as what it is, not
// refused later for what it leads to.
TEST(InputValidation, TheFirstValueIsCheckedLikeTheOthers) {
	TimeMap m;
	ASSERT_TRUE(m.assign_finalized({0.0, 1.0}, {0.0, 2.0}).ok());
	for (double bad : {kNaN, kInf}) {
		std::vector<double> out;
		const Status keys = retime_keys(m, {bad, 0.5}, {}, &out);
		EXPECT_EQ(keys.code, Code::not_finite) << bad;
		EXPECT_EQ(keys.message, "key 0 has a time that is not a finite number") << bad;
		MotionPath path;
		const Status time = path.build({bad, 1.0}, {{0, 0, 0}, {1, 0, 0}}, 1.0, 0.0);
		EXPECT_EQ(time.code, Code::not_finite) << bad;
		EXPECT_EQ(time.message, "sample 0 is not a finite number") << bad;
		EXPECT_EQ(path.build({0.0, 1.0}, {{bad, 0, 0}, {1, 0, 0}}, 1.0, 0.0).code, Code::not_finite) << bad;
		const std::vector<double> y{0.0, 0.1, 0.3, 0.2, 0.5};
		EXPECT_EQ(trend_filter({bad, 1, 2, 3, 4}, y, 1.0), y) << bad;
		const std::vector<double> first_bad{bad, 0.1, 0.3, 0.2, 0.5};
		const std::vector<double> kept = trend_filter({0, 1, 2, 3, 4}, first_bad, 1.0);
		ASSERT_EQ(kept.size(), first_bad.size());
		EXPECT_TRUE(kept[0] == bad || (std::isnan(bad) && std::isnan(kept[0]))) << bad;
		EXPECT_EQ(std::vector<double>(kept.begin() + 1, kept.end()), std::vector<double>(first_bad.begin() + 1, first_bad.end())) << bad;
	}
}

} // namespace
} // namespace dragimation
