// The time map of a performance (paper 4.4): monotonic (source, playback)
// tuples, post-processed so every source time of the animation has a
// playback time.
#pragma once

#include <cstddef>
#include <vector>

#include "status.h"

namespace dragimation {

class TimeMap {
public:
	// Acting slower or faster than this is a mistake in a setting, not a
	// performance: the resulting timing would be 100 times off.
	static constexpr double kMinActingSpeed = 0.01;
	static constexpr double kMaxActingSpeed = 100.0;

	// Records one tuple while acting. Rejects a source time that goes back
	// and a playback time that does not move forward: the forward-only rule.
	Status add(double source, double playback);

	// Aligns playback to the first tuple's source time (scaled by the acting
	// speed: acted at 0.5x, the result plays twice as fast), then covers the
	// animation's range [t0, t1]: (t0, t0) before, (t1, t1 + dilation) after.
	Status finalize(double t0, double t1, double acting_speed);

	// Replaces the map with an already finalized one.
	Status assign_finalized(const std::vector<double> &source, const std::vector<double> &playback);
	// The same for the lists of a saved file, which must also hold only
	// finite numbers with room in a 32-bit float (key times are stored as
	// such) and no negative playback time. Every refusal is invalid_data:
	// whatever is wrong with a file's content is bad data.
	Status assign_saved(const std::vector<double> &source, const std::vector<double> &playback);

	void clear();
	bool finalized() const { return finalized_; }
	std::size_t size() const { return source_.size(); }
	const std::vector<double> &source() const { return source_; }
	const std::vector<double> &playback() const { return playback_; }

	// Source time shown at playback time p (the performance's forward map).
	// Where the map is the identity (an end or a stretch with source =
	// playback) it is p bit for bit; at a tuple's playback time, that tuple's
	// source time. NaN in gives NaN out, here and in playback_at and rate_at.
	double source_at(double playback) const;
	// source_at(playback), bit for bit, found from *cursor on, as
	// playback_at(source, cursor) is.
	double source_at(double playback, std::size_t *cursor) const;
	// The first playback time at which the performance reached source time s:
	// the inverse that retiming uses. Outside the map both extend with slope 1.
	double playback_at(double source) const;
	// playback_at(source), bit for bit, found from *cursor on (the index it
	// found last; 0 to start): a sweep of rising source times costs a step
	// or two a call, where each search of a long map misses the cache.
	double playback_at(double source, std::size_t *cursor) const;
	// How many playback seconds one source second takes around source time
	// s: the slope of the map's stretch there (1 outside the map).
	double rate_at(double source) const;

private:
	// playback_at between tuple j - 1 and j, j the first whose source time
	// reaches s (s within the map).
	double playback_before(double s, std::size_t j) const;
	// source_at between tuple j - 1 and j, j the first whose playback time
	// is past p (p within the map).
	double source_before(double p, std::size_t j) const;

	std::vector<double> source_;
	std::vector<double> playback_;
	bool finalized_ = false;
};

} // namespace dragimation
