#include "time_map_class.h"

#include <cmath>

#include "../core/key_retimer.h"
#include "../core/map_compose.h"
#include "../core/map_pack.h"
#include "../core/map_simplify.h"
#include "../core/monotone_fit.h"
#include "time_map_reader.h"

namespace dragimation {

std::int64_t TimeMapClass::add(double source, double playback) {
	return report(map.add(source, playback));
}

std::int64_t TimeMapClass::finalize(double t0, double t1, double acting_speed) {
	return report(map.finalize(t0, t1, acting_speed));
}

gdx::Dictionary TimeMapClass::to_dictionary() const {
	gdx::Dictionary d;
	d.set("format", gdx::to_variant(std::string("dragimation-time-map")));
	d.set("version", gdx::to_variant(std::int64_t{1}));
	d.set("source", gdx::to_variant(map.source()));
	d.set("playback", gdx::to_variant(map.playback()));
	return d;
}

std::int64_t TimeMapClass::from_dictionary(const gdx::Dictionary &d) {
	return report(read_time_map(d, &map));
}

std::vector<double> TimeMapClass::fit_non_decreasing(const std::vector<double> &values, const std::vector<double> &at) {
	std::vector<double> out;
	report(dragimation::fit_non_decreasing(values, at, &out));
	return out;
}

std::int64_t TimeMapClass::simplify(double tolerance, double quantum) {
	TimeMap out;
	const Status s = simplify_map(map, tolerance, quantum, &out);
	if (s.ok()) {
		map = std::move(out);
	}
	return report(s);
}

namespace {

// A packed timing's coarsest grid (seconds) in steps a second, or 0 when it
// is no positive number of seconds.
double steps_of(double quantum) {
	return quantum > 0.0 && std::isfinite(quantum) ? std::round(1.0 / quantum) : 0.0;
}

} // namespace

std::string TimeMapClass::pack(double quantum) {
	const double steps = steps_of(quantum);
	if (!(steps >= 1.0)) {
		report(Status::fail(Code::invalid_argument, "the packed timing's grid must be a positive number of seconds, at most 1"));
		return std::string();
	}
	report(Status::success());
	return to_base64(pack_map(map, steps));
}

std::int64_t TimeMapClass::unpack(const std::string &base64, std::int64_t count, double quantum) {
	const double steps = steps_of(quantum);
	if (!(steps >= 1.0)) {
		return report(Status::fail(Code::invalid_argument, "the packed timing's grid must be a positive number of seconds, at most 1"));
	}
	std::string stream;
	if (!from_base64(base64, &stream)) {
		return report(Status::fail(Code::invalid_data, "the packed timing is not base64"));
	}
	TimeMap out;
	const Status s = count < 1 ? Status::fail(Code::invalid_data, "the packed timing holds no tuple")
	                           : unpack_map(stream, static_cast<std::size_t>(count), steps, &out);
	if (s.ok()) {
		map = std::move(out);
	}
	return report(s);
}

std::int64_t TimeMapClass::compose_after(const std::vector<double> &first_source, const std::vector<double> &first_playback) {
	TimeMap first;
	Status s = first.assign_finalized(first_source, first_playback);
	TimeMap out;
	if (s.ok()) {
		s = compose_maps(first, map, &out);
	}
	if (s.ok()) {
		map = std::move(out);
	}
	return report(s);
}

std::vector<double> TimeMapClass::retime_keys(
        const std::vector<double> &times, double min_separation, double relative_separation, double snap_step) {
	RetimeOptions options;
	options.min_separation = min_separation;
	options.relative_separation = relative_separation;
	options.snap_step = snap_step;
	std::vector<double> out;
	const Status s = dragimation::retime_keys(map, times, options, &out);
	report(s);
	return s.ok() ? out : std::vector<double>{};
}

std::vector<double> TimeMapClass::scale_in_handles(
        const std::vector<double> &old_times, const std::vector<double> &new_times, const std::vector<double> &offsets) {
	std::vector<double> out(offsets);
	const Status s = scale_handles(map, old_times, new_times, &out, nullptr);
	report(s);
	return s.ok() ? out : std::vector<double>{};
}

std::vector<double> TimeMapClass::scale_out_handles(
        const std::vector<double> &old_times, const std::vector<double> &new_times, const std::vector<double> &offsets) {
	std::vector<double> out(offsets);
	const Status s = scale_handles(map, old_times, new_times, nullptr, &out);
	report(s);
	return s.ok() ? out : std::vector<double>{};
}

void TimeMapClass::bind(gdx::ClassBinder<TimeMapClass> &b) {
	b.method<&TimeMapClass::add>("add", {"source", "playback"});
	b.method<&TimeMapClass::finalize>("finalize", {"t0", "t1", "acting_speed"});
	b.method<&TimeMapClass::clear>("clear");
	b.message_getter<&TimeMapClass::get_error_message>("get_error_message");
	b.method<&TimeMapClass::is_finalized>("is_finalized");
	b.method<&TimeMapClass::size>("size");
	b.method<&TimeMapClass::get_source>("get_source");
	b.method<&TimeMapClass::get_playback>("get_playback");
	b.method<&TimeMapClass::source_at>("source_at", {"playback"});
	b.method<&TimeMapClass::playback_at>("playback_at", {"source"});
	b.method<&TimeMapClass::to_dictionary>("to_dictionary");
	b.method<&TimeMapClass::from_dictionary>("from_dictionary", {"data"});
	b.method<&TimeMapClass::fit_non_decreasing>("fit_non_decreasing", {"values", "at"});
	b.method<&TimeMapClass::retime_keys>("retime_keys", {"times", "min_separation", "relative_separation", "snap_step"});
	b.method<&TimeMapClass::simplify>("simplify", {"tolerance", "quantum"});
	b.method<&TimeMapClass::pack>("pack", {"quantum"});
	b.method<&TimeMapClass::unpack>("unpack", {"base64", "count", "quantum"});
	b.method<&TimeMapClass::compose_after>("compose_after", {"first_source", "first_playback"});
	b.method<&TimeMapClass::scale_in_handles>("scale_in_handles", {"old_times", "new_times", "offsets"});
	b.method<&TimeMapClass::scale_out_handles>("scale_out_handles", {"old_times", "new_times", "offsets"});
}

} // namespace dragimation
