#include "time_map.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <string>

namespace dragimation {

Status TimeMap::add(double source, double playback) {
	if (finalized_) {
		return Status::fail(Code::invalid_argument, "the time map is already finalized");
	}
	if (!std::isfinite(source) || !std::isfinite(playback)) {
		return Status::fail(Code::not_finite, "time map tuples must be finite numbers");
	}
	if (!source_.empty()) {
		if (source < source_.back()) {
			return Status::fail(Code::not_monotonic, "source time went backwards; a performance only moves forward");
		}
		if (!(playback > playback_.back())) {
			return Status::fail(Code::not_monotonic, "playback time must increase with every tuple");
		}
	}
	source_.push_back(source);
	playback_.push_back(playback);
	return Status::success();
}

Status TimeMap::finalize(double t0, double t1, double acting_speed) {
	if (finalized_) {
		return Status::fail(Code::invalid_argument, "the time map is already finalized");
	}
	if (source_.empty()) {
		return Status::fail(Code::too_few, "nothing was performed: the time map is empty");
	}
	if (!std::isfinite(t0) || !std::isfinite(t1) || !(t1 >= t0)) {
		return Status::fail(Code::invalid_argument, "the animation range is not valid");
	}
	if (!(acting_speed >= kMinActingSpeed && acting_speed <= kMaxActingSpeed)) {
		return Status::fail(Code::invalid_argument, "acting speed must be a number from 0.01 to 100");
	}
	const double first_source = source_.front();
	const double first_playback = playback_.front();
	if (first_source < t0 || source_.back() > t1) {
		return Status::fail(Code::invalid_argument, "the performance left the animation's time range");
	}
	std::vector<double> src;
	std::vector<double> pb;
	src.reserve(source_.size() + 2);
	pb.reserve(source_.size() + 2);
	if (first_source > t0) {
		src.push_back(t0);
		pb.push_back(t0);
	}
	for (std::size_t i = 0; i < source_.size(); ++i) {
		src.push_back(source_[i]);
		pb.push_back(first_source + (playback_[i] - first_playback) * acting_speed);
	}
	const double dilation = pb.back() - src.back();
	if (src.back() < t1) {
		src.push_back(t1);
		pb.push_back(t1 + dilation);
	}
	// Scaling can round two close playback times together, or overflow.
	for (std::size_t i = 0; i < pb.size(); ++i) {
		if (!std::isfinite(pb[i])) {
			return Status::fail(Code::not_finite, "the performance's playback times overflow once scaled by the acting speed");
		}
		if (i > 0 && !(pb[i] > pb[i - 1])) {
			return Status::fail(Code::not_monotonic, "playback times too close to tell apart after scaling");
		}
	}
	source_ = std::move(src);
	playback_ = std::move(pb);
	finalized_ = true;
	return Status::success();
}

Status TimeMap::assign_finalized(const std::vector<double> &source, const std::vector<double> &playback) {
	if (source.size() != playback.size()) {
		return Status::fail(Code::invalid_argument, "source and playback differ in length");
	}
	if (source.empty()) {
		return Status::fail(Code::too_few, "a time map needs at least one tuple");
	}
	for (std::size_t i = 0; i < source.size(); ++i) {
		if (!std::isfinite(source[i]) || !std::isfinite(playback[i])) {
			return Status::fail(Code::not_finite, "tuple " + std::to_string(i) + " is not a finite number");
		}
		if (i > 0 && source[i] < source[i - 1]) {
			return Status::fail(Code::not_monotonic, "source times decrease at tuple " + std::to_string(i));
		}
		if (i > 0 && !(playback[i] > playback[i - 1])) {
			return Status::fail(Code::not_monotonic, "playback times do not strictly increase at tuple " + std::to_string(i));
		}
	}
	source_ = source;
	playback_ = playback;
	finalized_ = true;
	return Status::success();
}

namespace {

Status check_saved(const std::vector<double> &times, const char *name) {
	for (std::size_t i = 0; i < times.size(); ++i) {
		if (!std::isfinite(times[i]) || std::fabs(times[i]) > static_cast<double>(FLT_MAX)) {
			return Status::fail(
			        Code::invalid_data, std::string("time map \"") + name + "\" entry " + std::to_string(i) +
			                                    " is not a finite number with room in a 32-bit float (key times are stored as such)");
		}
	}
	return Status::success();
}

} // namespace

Status TimeMap::assign_saved(const std::vector<double> &source, const std::vector<double> &playback) {
	Status s = check_saved(source, "source");
	if (s.ok()) {
		s = check_saved(playback, "playback");
	}
	if (!s.ok()) {
		return s;
	}
	for (std::size_t i = 0; i < playback.size(); ++i) {
		if (playback[i] < 0.0) {
			return Status::fail(
			        Code::invalid_data, "time map \"playback\" entry " + std::to_string(i) + " is negative (a key there would never play)");
		}
	}
	s = assign_finalized(source, playback);
	if (!s.ok()) {
		// A map that breaks the invariants is bad content, whatever its code here.
		return Status::fail(Code::invalid_data, s.message);
	}
	return s;
}

void TimeMap::clear() {
	source_.clear();
	playback_.clear();
	finalized_ = false;
}

double TimeMap::source_at(double p) const {
	if (std::isnan(p)) {
		return p; // no stretch holds NaN: searching for one would read past the end
	}
	if (source_.empty()) {
		return p;
	}
	// An untouched end or stretch (source = playback) gives p back bit for
	// bit, and a tuple's playback time its source time: s + (p - s) and an
	// interpolation at u = 0 can round away from them (-0.0 + 0.0 is +0.0).
	if (p <= playback_.front()) {
		return source_.front() == playback_.front() ? p : source_.front() + (p - playback_.front());
	}
	if (p >= playback_.back()) {
		return source_.back() == playback_.back() ? p : source_.back() + (p - playback_.back());
	}
	auto it = std::upper_bound(playback_.begin(), playback_.end(), p);
	return source_before(p, static_cast<std::size_t>(it - playback_.begin()));
}

double TimeMap::source_at(double p, std::size_t *cursor) const {
	if (std::isnan(p) || source_.empty() || p <= playback_.front() || p >= playback_.back()) {
		return source_at(p);
	}
	std::size_t j = *cursor < playback_.size() ? *cursor : 0;
	if (j > 0 && !(playback_[j - 1] <= p)) {
		// p went back: every tuple before j must be at or before it.
		j = 0;
	}
	constexpr int kSteps = 8;
	for (int step = 0; step < kSteps && playback_[j] <= p; ++step) {
		++j;
	}
	if (playback_[j] <= p) {
		j = static_cast<std::size_t>(
		        std::upper_bound(playback_.begin() + static_cast<std::ptrdiff_t>(j), playback_.end(), p) - playback_.begin());
	}
	*cursor = j;
	return source_before(p, j);
}

double TimeMap::source_before(double p, std::size_t j) const {
	if (playback_[j - 1] == p) {
		return source_[j - 1];
	}
	if (source_[j - 1] == playback_[j - 1] && source_[j] == playback_[j]) {
		return p;
	}
	const double u = (p - playback_[j - 1]) / (playback_[j] - playback_[j - 1]);
	return source_[j - 1] + (source_[j] - source_[j - 1]) * u;
}

double TimeMap::playback_at(double s) const {
	if (std::isnan(s)) {
		return s;
	}
	if (source_.empty()) {
		return s;
	}
	if (s < source_.front()) {
		return playback_.front() + (s - source_.front());
	}
	if (s > source_.back()) {
		return playback_.back() + (s - source_.back());
	}
	// First tuple whose source reaches s: during a hold the key plays when the
	// performance arrived, not when it left.
	auto it = std::lower_bound(source_.begin(), source_.end(), s);
	return playback_before(s, static_cast<std::size_t>(it - source_.begin()));
}

double TimeMap::playback_at(double s, std::size_t *cursor) const {
	if (std::isnan(s) || source_.empty() || s < source_.front() || s > source_.back()) {
		return playback_at(s);
	}
	std::size_t j = *cursor < source_.size() ? *cursor : 0;
	if (j > 0 && !(source_[j - 1] < s)) {
		// s went back: every tuple before j must lie before it.
		j = 0;
	}
	// A few steps, then a search of what is left: j ends as lower_bound
	// from the start would, as every tuple before it lies before s.
	constexpr int kSteps = 8;
	for (int step = 0; step < kSteps && source_[j] < s; ++step) {
		++j;
	}
	if (source_[j] < s) {
		j = static_cast<std::size_t>(
		        std::lower_bound(source_.begin() + static_cast<std::ptrdiff_t>(j), source_.end(), s) - source_.begin());
	}
	*cursor = j;
	return playback_before(s, j);
}

double TimeMap::playback_before(double s, std::size_t j) const {
	if (source_[j] == s || j == 0) {
		return playback_[j];
	}
	const double s0 = source_[j - 1];
	const double p0 = playback_[j - 1];
	const double rate = (playback_[j] - p0) / (source_[j] - s0);
	if (rate == 1.0 && p0 == s0) {
		return s; // an untouched stretch keeps its keys bit for bit
	}
	return p0 + (s - s0) * rate;
}

} // namespace dragimation

namespace dragimation {

double TimeMap::rate_at(double s) const {
	if (std::isnan(s)) {
		return s;
	}
	if (source_.size() < 2 || s < source_.front() || s > source_.back()) {
		return 1.0;
	}
	// The stretch that holds s and has source length: a hold has none.
	auto it = std::upper_bound(source_.begin(), source_.end(), s);
	std::size_t j = static_cast<std::size_t>(it - source_.begin());
	if (j >= source_.size()) {
		j = source_.size() - 1;
	}
	while (j > 0 && !(source_[j] > source_[j - 1])) {
		--j;
	}
	if (j == 0) {
		return 1.0;
	}
	return (playback_[j] - playback_[j - 1]) / (source_[j] - source_[j - 1]);
}

} // namespace dragimation
