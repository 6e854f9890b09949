#include "map_compose.h"

#include <algorithm>
#include <vector>

namespace dragimation {

Status compose_maps(const TimeMap &first, const TimeMap &then, TimeMap *out) {
	if (!first.finalized() || !then.finalized()) {
		return Status::fail(Code::not_finalized, "both timings must be finalized before they are composed");
	}
	const std::vector<double> &first_playback = first.playback();
	const std::vector<double> &then_source = then.source();
	const std::vector<double> &then_playback = then.playback();
	std::vector<double> middle;
	middle.reserve(first_playback.size() + then_source.size());
	std::merge(first_playback.begin(), first_playback.end(), then_source.begin(), then_source.end(), std::back_inserter(middle));
	std::vector<double> source;
	std::vector<double> playback;
	source.reserve(middle.size());
	playback.reserve(middle.size());
	auto append = [&](double s, double p) {
		if (!playback.empty() && !(p > playback.back())) {
			return;
		}
		source.push_back(s);
		playback.push_back(p);
	};
	std::size_t j = 0;
	// Both lookups sweep up their maps as x rises.
	std::size_t cursor = 0;
	std::size_t forward = 0;
	for (std::size_t i = 0; i < middle.size(); ++i) {
		const double x = middle[i];
		if (i > 0 && x == middle[i - 1]) {
			continue;
		}
		const double s = first.source_at(x, &forward);
		while (j < then_source.size() && then_source[j] < x) {
			++j;
		}
		if (j < then_source.size() && then_source[j] == x) {
			while (j < then_source.size() && then_source[j] == x) {
				append(s, then_playback[j]);
				++j;
			}
		} else {
			append(s, then.playback_at(x, &cursor));
		}
	}
	// The merged times go before the map copies the result: with long maps
	// the copies are what a pass's memory is made of.
	std::vector<double>().swap(middle);
	TimeMap composed;
	// The kept timing stores the result: it must be what a saved map may be.
	const Status status = composed.assign_saved(source, playback);
	if (!status.ok()) {
		return status;
	}
	*out = std::move(composed);
	return Status::success();
}

} // namespace dragimation
