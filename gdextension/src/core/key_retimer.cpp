#include "key_retimer.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace dragimation {

Status retime_keys(const TimeMap &map, const std::vector<double> &times, const RetimeOptions &options, std::vector<double> *out) {
	if (!map.finalized()) {
		return Status::fail(Code::not_finalized, "the time map must be finalized before retiming");
	}
	if (!(options.min_separation > 0.0) || !std::isfinite(options.min_separation)) {
		return Status::fail(Code::invalid_argument, "minimum key separation must be positive");
	}
	if (!(options.relative_separation >= 0.0) || !std::isfinite(options.relative_separation)) {
		return Status::fail(Code::invalid_argument, "relative key separation must be zero or positive");
	}
	if (!(options.snap_step >= 0.0) || !std::isfinite(options.snap_step)) {
		return Status::fail(Code::invalid_argument, "snap step must be zero or positive");
	}
	for (std::size_t i = 0; i < times.size(); ++i) {
		if (!std::isfinite(times[i])) {
			return Status::fail(Code::not_finite, "key " + std::to_string(i) + " has a time that is not a finite number");
		}
		if (i > 0 && !(times[i] > times[i - 1])) {
			return Status::fail(Code::unsorted, "key times are not strictly increasing at key " + std::to_string(i));
		}
	}
	std::vector<double> result(times.size());
	const double step = options.snap_step;
	// The keys rise, so their lookups sweep up the map.
	std::size_t cursor = 0;
	for (std::size_t i = 0; i < times.size(); ++i) {
		double t = map.playback_at(times[i], &cursor);
		if (!std::isfinite(t)) {
			return Status::fail(Code::not_finite, "key " + std::to_string(i) + " would move to a time that is not a finite number");
		}
		if (step > 0.0) {
			// A key the map leaves where it is stays there, on the grid or not
			// (the keys before a re-acted part keep their times exactly), unless
			// the key before it lands closer than the gap keys keep (or past
			// it): then, like a snapped key that collides, it goes to the next
			// free frame. Where frames are shorter than the gap Godot needs
			// between two keys at that time (a fine step late in a long clip),
			// the next free frame is the first that far from the key before.
			const bool left_in_place = t == times[i];
			if (!left_in_place) {
				t = std::round(t / step) * step;
			}
			if (i > 0) {
				const double previous = result[i - 1];
				const double host = options.relative_separation * std::max(std::abs(previous), std::abs(t));
				const double gap = std::max(std::min(options.min_separation, times[i] - times[i - 1]), host);
				if (left_in_place ? t - previous < gap : t < previous + std::max(step, host)) {
					t = host > step ? std::ceil((previous + host) / step) * step : std::round((previous + step) / step) * step;
				}
			}
		} else if (i > 0) {
			const double previous = result[i - 1];
			const double wanted = std::min(options.min_separation, times[i] - times[i - 1]);
			const double host = options.relative_separation * std::max(std::abs(previous), std::abs(t));
			const double gap = std::max(wanted, host);
			if (t - previous < gap) {
				t = previous + gap;
			}
		}
		if (i > 0 && !(t > result[i - 1])) {
			// At times this large a double cannot hold two keys the gap apart.
			return Status::fail(Code::not_monotonic,
			        "key " + std::to_string(i) + " would land on the key before it (times too large to keep keys apart)");
		}
		result[i] = t;
	}
	*out = std::move(result);
	return Status::success();
}

namespace {

double local_rate(const TimeMap &map, double s) {
	const double rate = map.rate_at(s);
	return (rate > 0.0 && std::isfinite(rate)) ? rate : 1.0;
}

} // namespace

Status scale_handles(const TimeMap &map, const std::vector<double> &old_times, const std::vector<double> &new_times,
        std::vector<double> *in_offsets, std::vector<double> *out_offsets) {
	const std::size_t n = old_times.size();
	if (new_times.size() != n || (in_offsets != nullptr && in_offsets->size() != n) ||
	        (out_offsets != nullptr && out_offsets->size() != n)) {
		return Status::fail(Code::invalid_argument, "old times, new times and handle offsets must have one entry per key");
	}
	for (std::size_t i = 0; i < n; ++i) {
		double in_ratio;
		double out_ratio;
		if (i > 0) {
			in_ratio = (new_times[i] - new_times[i - 1]) / (old_times[i] - old_times[i - 1]);
		} else {
			in_ratio = local_rate(map, old_times[i]);
		}
		if (i + 1 < n) {
			out_ratio = (new_times[i + 1] - new_times[i]) / (old_times[i + 1] - old_times[i]);
		} else {
			out_ratio = local_rate(map, old_times[i]);
		}
		if (in_offsets != nullptr) {
			(*in_offsets)[i] *= in_ratio;
		}
		if (out_offsets != nullptr) {
			(*out_offsets)[i] *= out_ratio;
		}
	}
	for (std::size_t i = 0; i < n; ++i) {
		if ((in_offsets != nullptr && !std::isfinite((*in_offsets)[i])) || (out_offsets != nullptr && !std::isfinite((*out_offsets)[i]))) {
			return Status::fail(Code::not_finite, "handle " + std::to_string(i) + " would get an offset that is not a finite number");
		}
	}
	return Status::success();
}

} // namespace dragimation
