#include "time_map_class.h"

#include "../core/key_retimer.h"
#include "status_code.h"

namespace dragimation {

namespace {

constexpr const char *kFormat = "dragimation-time-map";
constexpr std::int64_t kVersion = 1;

} // namespace

bool TimeMapClass::add(double source, double playback) {
	const Status s = map.add(source, playback);
	error = s.message;
	return s.ok();
}

std::int64_t TimeMapClass::finalize(double t0, double t1, double acting_speed) {
	const Status s = map.finalize(t0, t1, acting_speed);
	error = s.message;
	return error_code(s);
}

void TimeMapClass::clear() {
	map.clear();
	error.clear();
}

gdx::Dictionary TimeMapClass::to_dictionary() const {
	gdx::Dictionary d;
	d.set("format", gdx::to_variant(std::string(kFormat)));
	d.set("version", gdx::to_variant(kVersion));
	d.set("source", gdx::to_variant(map.source()));
	d.set("playback", gdx::to_variant(map.playback()));
	return d;
}

std::int64_t TimeMapClass::from_dictionary(const gdx::Dictionary &d) {
	std::string format;
	std::int64_t version = 0;
	std::vector<double> source;
	std::vector<double> playback;
	const gdx::Variant *v = d.get("format");
	if (v == nullptr || !gdx::from_variant(*v, &format) || format != kFormat) {
		error = "not a Dragimation time map (\"format\" must be \"dragimation-time-map\")";
		return 30;
	}
	v = d.get("version");
	if (v == nullptr || !gdx::from_variant(*v, &version) || version != kVersion) {
		error = "unsupported time map version (this build reads version 1)";
		return 30;
	}
	v = d.get("source");
	if (v == nullptr || !gdx::from_variant(*v, &source)) {
		error = "time map \"source\" is missing or not an array of numbers";
		return 30;
	}
	v = d.get("playback");
	if (v == nullptr || !gdx::from_variant(*v, &playback)) {
		error = "time map \"playback\" is missing or not an array of numbers";
		return 30;
	}
	TimeMap loaded;
	const Status s = loaded.assign_finalized(source, playback);
	error = s.message;
	if (s.ok()) {
		map = loaded;
	}
	return error_code(s);
}

std::vector<double> TimeMapClass::retime_keys(
        const std::vector<double> &times, double min_separation, double relative_separation, double snap_step) {
	RetimeOptions options;
	options.min_separation = min_separation;
	options.relative_separation = relative_separation;
	options.snap_step = snap_step;
	std::vector<double> out;
	const Status s = dragimation::retime_keys(map, times, options, &out);
	error = s.message;
	return s.ok() ? out : std::vector<double>{};
}

std::vector<double> TimeMapClass::scale_in_handles(
        const std::vector<double> &old_times, const std::vector<double> &new_times, const std::vector<double> &offsets) const {
	std::vector<double> out(offsets);
	if (old_times.size() == new_times.size() && offsets.size() == old_times.size()) {
		scale_handles(map, old_times, new_times, &out, nullptr);
	}
	return out;
}

std::vector<double> TimeMapClass::scale_out_handles(
        const std::vector<double> &old_times, const std::vector<double> &new_times, const std::vector<double> &offsets) const {
	std::vector<double> out(offsets);
	if (old_times.size() == new_times.size() && offsets.size() == old_times.size()) {
		scale_handles(map, old_times, new_times, nullptr, &out);
	}
	return out;
}

void TimeMapClass::bind(gdx::ClassBinder<TimeMapClass> &b) {
	b.method<&TimeMapClass::add>("add", {"source", "playback"});
	b.method<&TimeMapClass::finalize>("finalize", {"t0", "t1", "acting_speed"});
	b.method<&TimeMapClass::clear>("clear");
	b.method<&TimeMapClass::get_error>("get_error");
	b.method<&TimeMapClass::is_finalized>("is_finalized");
	b.method<&TimeMapClass::size>("size");
	b.method<&TimeMapClass::get_source>("get_source");
	b.method<&TimeMapClass::get_playback>("get_playback");
	b.method<&TimeMapClass::source_at>("source_at", {"playback"});
	b.method<&TimeMapClass::playback_at>("playback_at", {"source"});
	b.method<&TimeMapClass::to_dictionary>("to_dictionary");
	b.method<&TimeMapClass::from_dictionary>("from_dictionary", {"data"});
	b.method<&TimeMapClass::retime_keys>("retime_keys", {"times", "min_separation", "relative_separation", "snap_step"});
	b.method<&TimeMapClass::scale_in_handles>("scale_in_handles", {"old_times", "new_times", "offsets"});
	b.method<&TimeMapClass::scale_out_handles>("scale_out_handles", {"old_times", "new_times", "offsets"});
}

} // namespace dragimation
