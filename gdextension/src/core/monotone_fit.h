// The non-decreasing sequence nearest (least squares) to a performance's
// source times, so a shaky hand is neither ratcheted forward (taking each
// time as at least the one before) nor lost (dropping those that go back).
//
// Pool adjacent violators, with one change: a pooled block would stand flat
// at its mean, which it reaches at its first event, early by half the block.
// Inside a pooled block the values run linearly in time between the centres
// of the blocks beside it instead (still non-decreasing: the blocks' means
// are).
#pragma once

#include <vector>

#include "status.h"

namespace dragimation {

// values[i] was shown at time at[i] (non-decreasing). On success out holds
// one value per event, non-decreasing. Refuses lists of different sizes and
// values or times that are not finite numbers (out is then left empty).
Status fit_non_decreasing(const std::vector<double> &values, const std::vector<double> &at, std::vector<double> *out);

} // namespace dragimation
