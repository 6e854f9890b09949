#include "map_simplify.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dragimation {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// x to a multiple of quantum (per_second: steps a second, 0: x as it is),
// as the double nearest to it (so the text format writes it in its few
// digits).
double rounded(double x, double per_second) {
	return per_second > 0.0 ? std::round(x * per_second) / per_second : x;
}

// The slopes from (from_s, from_p) that pass within tolerance of (s, p),
// narrowed into [*low, *high] (none left: *low > *high).
void narrow(double from_s, double from_p, double s, double p, double tolerance, double *low, double *high) {
	const double d = s - from_s;
	if (d == 0.0) {
		if (!(std::fabs(p - from_p) <= tolerance)) {
			*low = kInf;
			*high = -kInf;
		}
		return;
	}
	const double a = (p - tolerance - from_p) / d;
	const double b = (p + tolerance - from_p) / d;
	*low = std::max(*low, std::min(a, b));
	*high = std::min(*high, std::max(a, b));
}

// Rounded ten times finer at each level past the first, so a time takes no
// more digits than the tolerance asks of it (a time a step finer costs the
// coded timing over three bits); at kExact a tuple's times are its own. A
// hold's playback times are rounded kHoldFiner times finer than the others:
// a key at a hold plays when the performance arrived there, and the hold
// itself is kept exact in source.
constexpr int kExact = 5;
constexpr double kFiner = 10.0;
constexpr double kHoldFiner = 100.0;

// The tuples the greedy pass keeps: the map's own times, and the level each
// is rounded at.
struct Kept {
	std::vector<double> source;
	std::vector<double> playback;
	std::vector<int> level;
};

// The greedy pass: from each kept tuple, the longest chord whose slope keeps
// every tuple it skips within tolerance (a cone of slopes narrowed by each).
// The chords run between the kept tuples as they will be rounded (to
// per_second steps, 0: not at all; a hold's source time excepted; finer
// where the tuple rounded would leave the tolerance or the order), so the
// rounding is part of each chord's error rather than added to it: a chord at
// the edge of the tolerance left no room for a coarse resolution.
Kept fewest(const TimeMap &map, double tolerance, double per_second) {
	const std::vector<double> &s = map.source();
	const std::vector<double> &p = map.playback();
	const std::size_t n = s.size();
	auto in_hold = [&](std::size_t i) { return (i > 0 && s[i - 1] == s[i]) || (i + 1 < n && s[i + 1] == s[i]); };
	// Tuple i at level: where it goes.
	auto place = [&](std::size_t i, int level, double *to_s, double *to_p) {
		if (level >= kExact || !(per_second > 0.0)) {
			*to_s = s[i];
			*to_p = p[i];
			return;
		}
		const double per = per_second * std::pow(kFiner, level);
		const bool hold = in_hold(i);
		*to_s = hold ? s[i] : rounded(s[i], per);
		*to_p = rounded(p[i], hold ? per_second * kHoldFiner : per_second);
	};
	Kept kept;
	double from_s = 0.0;
	double from_p = 0.0;
	std::size_t cursor = 0;
	// The coarsest level at which tuple i lies within tolerance of the map
	// and after the tuple kept last (first: there is none). A hold's tuples
	// keep their source time, and the map there plays the hold's start.
	auto level_of = [&](std::size_t i, bool first, double *to_s, double *to_p) {
		int level = 0;
		for (; level < kExact; ++level) {
			place(i, level, to_s, to_p);
			const bool hold = in_hold(i);
			const bool after = first || ((hold && s[i] == s[i - 1]) ? *to_s == from_s : *to_s > from_s);
			if (after && (first || *to_p > from_p) && (hold || std::fabs(map.playback_at(*to_s, &cursor) - *to_p) <= tolerance)) {
				return level;
			}
		}
		place(i, kExact, to_s, to_p);
		return level;
	};
	std::size_t anchor = 0;
	double low = -kInf;
	double high = kInf;
	// The same cone between the tuples as they are: a tuple the check
	// below has to make finer (or exact) still keeps its chords within.
	double exact_low = -kInf;
	double exact_high = kInf;
	auto keep = [&](std::size_t i, int level, double at_s, double at_p) {
		kept.source.push_back(s[i]);
		kept.playback.push_back(p[i]);
		kept.level.push_back(level);
		anchor = i;
		from_s = at_s;
		from_p = at_p;
		low = -kInf;
		high = kInf;
		exact_low = -kInf;
		exact_high = kInf;
		// Rounded back, the tuple as it was lies on the chord from it.
		if (s[i] > from_s) {
			narrow(from_s, from_p, s[i], p[i], tolerance, &low, &high);
		}
	};
	{
		double at_s = 0.0;
		double at_p = 0.0;
		const int level = level_of(0, true, &at_s, &at_p);
		keep(0, level, at_s, at_p);
	}
	// The candidate last seen that fits, as it would be kept.
	int fit_level = kExact;
	double fit_s = 0.0;
	double fit_p = 0.0;
	std::size_t j = 1;
	while (j < n) {
		double to_s = 0.0;
		double to_p = 0.0;
		if (s[j] == s[anchor]) {
			// Within a hold only its last tuple matters.
			if (j + 1 < n && s[j + 1] == s[j]) {
				++j;
				continue;
			}
			const int level = level_of(j, false, &to_s, &to_p);
			keep(j, level, to_s, to_p);
			++j;
			continue;
		}
		const bool fixed = j == n - 1 || s[j] == s[j - 1] || s[j] == s[j + 1] || p[j] == s[j];
		const int level = level_of(j, false, &to_s, &to_p);
		bool fits = to_s > from_s;
		if (fits) {
			const double slope = (to_p - from_p) / (to_s - from_s);
			// Rounded on, the tuple as it was lies on the chord to it.
			double own_low = low;
			double own_high = high;
			if (s[j] < to_s) {
				narrow(from_s, from_p, s[j], p[j], tolerance, &own_low, &own_high);
			}
			const double exact_slope = (p[j] - p[anchor]) / (s[j] - s[anchor]);
			fits = slope >= own_low && slope <= own_high && exact_slope >= exact_low && exact_slope <= exact_high;
		}
		if (!fits && j - 1 > anchor) {
			keep(j - 1, fit_level, fit_s, fit_p);
			continue;
		}
		if (fixed || !fits) {
			keep(j, level, to_s, to_p);
		} else {
			narrow(from_s, from_p, s[j], p[j], tolerance, &low, &high);
			narrow(s[anchor], p[anchor], s[j], p[j], tolerance, &exact_low, &exact_high);
			fit_level = level;
			fit_s = to_s;
			fit_p = to_p;
		}
		++j;
	}
	return kept;
}

// The indices of b's tuples beside every source time (a tuple of a or of b)
// where a and b are more than tolerance apart; empty when none is.
std::vector<std::size_t> apart(const TimeMap &a, const TimeMap &b, double tolerance) {
	std::vector<std::size_t> out;
	const std::vector<double> &bs = b.source();
	for (const TimeMap *m : {&a, &b}) {
		std::size_t in_a = 0;
		std::size_t in_b = 0;
		for (double x : m->source()) {
			if (!(std::fabs(a.playback_at(x, &in_a) - b.playback_at(x, &in_b)) <= tolerance)) {
				const auto first = std::lower_bound(bs.begin(), bs.end(), x);
				const auto last = std::upper_bound(bs.begin(), bs.end(), x);
				const std::size_t from = static_cast<std::size_t>(first - bs.begin());
				const std::size_t to = static_cast<std::size_t>(last - bs.begin());
				for (std::size_t k = from == 0 ? 0 : from - 1; k <= to && k < bs.size(); ++k) {
					out.push_back(k);
				}
			}
		}
	}
	return out;
}

} // namespace

Status simplify_map(const TimeMap &map, double tolerance, double quantum, TimeMap *out) {
	if (!map.finalized()) {
		return Status::fail(Code::not_finalized, "the time map must be finalized before it is simplified");
	}
	if (!(tolerance >= 0.0) || !std::isfinite(tolerance) || !(quantum >= 0.0) || !std::isfinite(quantum)) {
		return Status::fail(Code::invalid_argument, "the tolerance and the resolution must be 0 or more seconds");
	}
	if (map.size() <= 2) {
		TimeMap copy = map;
		*out = std::move(copy);
		return Status::success();
	}
	const double per_second = quantum > 0.0 ? std::round(1.0 / quantum) : 0.0;
	const Kept picked = fewest(map, tolerance * 0.9, per_second);
	const std::vector<double> &fs = picked.source;
	const std::vector<double> &fp = picked.playback;
	if (quantum > 0.0) {
		// Every tuple rounded as the greedy pass placed it; where that
		// still takes the result out of tolerance (or out of order), the
		// times beside it are rounded ten times finer, again and again to
		// ten thousand times, then those tuples are kept exact, until none
		// is out.
		const std::size_t n = fs.size();
		std::vector<int> level = picked.level;
		std::vector<double> rs(n);
		std::vector<double> rp(n);
		auto place = [&](std::size_t i) {
			if (level[i] >= kExact) {
				rs[i] = fs[i];
				rp[i] = fp[i];
				return;
			}
			// A hold's source time stays exact: moved, its jump would be
			// a whole hold away at the source times between.
			const bool hold = (i > 0 && fs[i - 1] == fs[i]) || (i + 1 < n && fs[i + 1] == fs[i]);
			const double per = per_second * std::pow(kFiner, level[i]);
			rs[i] = hold ? fs[i] : rounded(fs[i], per);
			rp[i] = rounded(fp[i], hold ? per_second * kHoldFiner : per_second);
		};
		for (std::size_t i = 0; i < n; ++i) {
			place(i);
		}
		auto finer = [&](std::size_t i) {
			// A hold's tuples stay alike, so a hold stays one.
			std::size_t from = i;
			while (from > 0 && fs[from - 1] == fs[i]) {
				--from;
			}
			for (std::size_t k = from; k < n && fs[k] == fs[i]; ++k) {
				level[k] = std::min(kExact, level[k] + 1);
				place(k);
			}
		};
		for (std::size_t round = 0; round <= 4 * n; ++round) {
			bool ordered = true;
			for (std::size_t i = 1; i < n; ++i) {
				const bool hold = fs[i] == fs[i - 1];
				if ((hold ? rs[i] != rs[i - 1] : !(rs[i] > rs[i - 1])) || !(rp[i] > rp[i - 1])) {
					if (level[i] < kExact || level[i - 1] < kExact) {
						finer(i);
						if (fs[i] != fs[i - 1]) {
							finer(i - 1);
						}
						ordered = false;
					}
				}
			}
			if (!ordered) {
				continue;
			}
			TimeMap shorter;
			if (!shorter.assign_finalized(rs, rp).ok()) {
				break;
			}
			std::vector<std::size_t> out_of_tolerance = apart(map, shorter, tolerance);
			// One step finer for each hold (or tuple) beside a miss.
			for (std::size_t &k : out_of_tolerance) {
				while (k > 0 && fs[k - 1] == fs[k]) {
					--k;
				}
			}
			std::sort(out_of_tolerance.begin(), out_of_tolerance.end());
			out_of_tolerance.erase(std::unique(out_of_tolerance.begin(), out_of_tolerance.end()), out_of_tolerance.end());
			if (out_of_tolerance.empty()) {
				*out = std::move(shorter);
				return Status::success();
			}
			bool changed = false;
			for (std::size_t k : out_of_tolerance) {
				changed = changed || level[k] < kExact;
				finer(k);
			}
			if (!changed) {
				break;
			}
		}
		// Not rounded at all: the chords between the exact tuples.
		const Kept exact = fewest(map, tolerance * 0.9, 0.0);
		TimeMap chosen;
		const Status status = chosen.assign_finalized(exact.source, exact.playback);
		if (!status.ok()) {
			return status;
		}
		*out = std::move(chosen);
		return Status::success();
	}
	// Made only here, not beside the rounded copies above: a long map's
	// copies are what a pass's memory is made of.
	TimeMap chosen;
	const Status status = chosen.assign_finalized(fs, fp);
	if (!status.ok()) {
		return status;
	}
	*out = std::move(chosen);
	return Status::success();
}

} // namespace dragimation
