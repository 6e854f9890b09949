// DragimationTimeMap: a performance's (source, playback) tuples and the key
// retiming that applies them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "../core/time_map.h"
#include "reporting.h"

namespace dragimation {

struct TimeMapClass : Reporting {
	TimeMap map;

	std::int64_t add(double source, double playback);
	std::int64_t finalize(double t0, double t1, double acting_speed);
	void clear() { map.clear(); }
	bool is_finalized() const { return map.finalized(); }
	std::int64_t size() const { return static_cast<std::int64_t>(map.size()); }
	std::vector<double> get_source() const { return map.source(); }
	std::vector<double> get_playback() const { return map.playback(); }
	double source_at(double playback) const { return map.source_at(playback); }
	double playback_at(double source) const { return map.playback_at(source); }
	gdx::Dictionary to_dictionary() const;
	std::int64_t from_dictionary(const gdx::Dictionary &d);
	std::vector<double> fit_non_decreasing(const std::vector<double> &values, const std::vector<double> &at);
	std::int64_t simplify(double tolerance, double quantum);
	std::string pack(double quantum);
	std::int64_t unpack(const std::string &base64, std::int64_t count, double quantum);
	std::int64_t compose_after(const std::vector<double> &first_source, const std::vector<double> &first_playback);
	std::vector<double> retime_keys(const std::vector<double> &times, double min_separation, double relative_separation, double snap_step);
	std::vector<double> scale_in_handles(
	        const std::vector<double> &old_times, const std::vector<double> &new_times, const std::vector<double> &offsets);
	std::vector<double> scale_out_handles(
	        const std::vector<double> &old_times, const std::vector<double> &new_times, const std::vector<double> &offsets);

	static void bind(gdx::ClassBinder<TimeMapClass> &b);
};

} // namespace dragimation
