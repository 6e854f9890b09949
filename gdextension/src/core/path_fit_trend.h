// The pace of a fitted drag, freed of the hand's jitter: the source times the
// fit gave each event, smoothed over playback time by an l1 trend filter
// (Kim, Koh, Boyd and Gorinevsky 2009): source time as a function of
// playback time is piecewise linear, with as few changes of pace as the
// jitter allows.
//
// Each event alone is as far off as the hand shakes (the fit's monotone
// assignment averages a few neighbours, no more), but a retime can only
// give each key a time and play the authored motion between keys at one
// pace: the events between two keys say together where that stretch was at
// each time. A quadratic smoother would round every change of pace (a key's
// time would drift towards its neighbours); the l1 penalty on the changes
// keeps each change where it happened. It is done in source time, not in
// arc length: the authored motion speeds up and slows down along its path
// (a jump eases in and out), and a constant pace is constant in source time.
#pragma once

#include <cstddef>
#include <vector>

#include "motion_path.h"
#include "vec.h"

namespace dragimation {

// More events than this is not filtered: the fitted times stand.
constexpr std::size_t kMaxTrendEvents = 2000000;

// The variance (px^2, per axis) of the hand's jitter, from the cursors'
// second differences (robust: their median), which the motion itself hardly
// touches between events milliseconds apart. 0 for fewer than three cursors.
double jitter_variance(const std::vector<Vec3> &cursors);

// Minimises 1/2 sum (y_i - x_i)^2 + lambda sum |change of slope of x|, the
// slope between values i and i+1 being (x_i+1 - x_i) / (t_i+1 - t_i);
// t strictly increasing. Returns y unchanged when the input does not fit
// (sizes differ, fewer than 4 values, a time not after the one before, a
// non-finite value, lambda not > 0, too many values).
std::vector<double> trend_filter(const std::vector<double> &t, const std::vector<double> &y, double lambda);

// Jitter (px^2 per axis, jitter_variance) up to this much is left alone: a
// pointer reporting whole pixels shows 0.24 from its rounding alone while it
// moves (the median estimate), and the quality bench's human-like performer
// (whole pixels, noise growing with speed, a minimum-jerk hand that stops at
// each key) up to about 1; filtering from 0.25 on made that performer's
// timing worse on two of the four scenes (by 0.003 and 0.008 frames) and
// better on one, where from 1 on it changes none.
constexpr double kSteadyVariance = 1.0;

// The source times of a fitted drag (arcs: one per event at event_times, the
// first the press), smoothed: lambda is stiffness (s, 0: off) times the
// jitter's variance beyond kSteadyVariance, as seconds of source time where
// the path moves at its typical speed. Every stretch between rests is
// filtered on its own; the press and the last event keep their times; the
// rest stay within the path's time range. The arcs' times, unfiltered, when
// the input does not fit.
std::vector<double> trend_times(
        const MotionPath &path, const std::vector<double> &event_times, const std::vector<double> &arcs, double stiffness, double variance);

} // namespace dragimation
