#include "map_simplify.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace dragimation {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The greedy pass: from each kept tuple, the longest chord whose slope keeps
// every tuple it skips within tolerance (a cone of slopes narrowed by each).
void fewest(const std::vector<double> &s, const std::vector<double> &p, double tolerance, std::vector<double> *out_s,
        std::vector<double> *out_p) {
	const std::size_t n = s.size();
	out_s->assign(1, s[0]);
	out_p->assign(1, p[0]);
	std::size_t anchor = 0;
	double low = -kInf;
	double high = kInf;
	auto keep = [&](std::size_t i) {
		out_s->push_back(s[i]);
		out_p->push_back(p[i]);
		anchor = i;
		low = -kInf;
		high = kInf;
	};
	std::size_t j = 1;
	while (j < n) {
		if (s[j] == s[anchor]) {
			// Within a hold only its last tuple matters.
			if (j + 1 < n && s[j + 1] == s[j]) {
				++j;
				continue;
			}
			keep(j);
			++j;
			continue;
		}
		const bool fixed = j == n - 1 || s[j] == s[j - 1] || s[j] == s[j + 1] || p[j] == s[j];
		const double span = s[j] - s[anchor];
		const double slope = (p[j] - p[anchor]) / span;
		if ((slope < low || slope > high) && j - 1 > anchor) {
			keep(j - 1);
			continue;
		}
		if (fixed) {
			keep(j);
		} else {
			low = std::max(low, (p[j] - tolerance - p[anchor]) / span);
			high = std::min(high, (p[j] + tolerance - p[anchor]) / span);
		}
		++j;
	}
}

// x to a multiple of quantum, as the double nearest to it (so the text
// format writes it in its few digits).
double rounded(double x, double per_second) {
	return std::round(x * per_second) / per_second;
}

// True when a and b are within tolerance at every tuple of either.
bool within(const TimeMap &a, const TimeMap &b, double tolerance) {
	for (const TimeMap *m : {&a, &b}) {
		for (double x : m->source()) {
			if (!(std::fabs(a.playback_at(x) - b.playback_at(x)) <= tolerance)) {
				return false;
			}
		}
	}
	return true;
}

} // namespace

Status simplify_map(const TimeMap &map, double tolerance, double quantum, TimeMap *out) {
	if (!map.finalized()) {
		return Status::fail(Code::not_finalized, "the time map must be finalized before it is simplified");
	}
	if (!(tolerance >= 0.0) || !std::isfinite(tolerance) || !(quantum >= 0.0) || !std::isfinite(quantum)) {
		return Status::fail(Code::invalid_argument, "the tolerance and the resolution must be 0 or more seconds");
	}
	const std::vector<double> &s = map.source();
	const std::vector<double> &p = map.playback();
	if (s.size() <= 2) {
		TimeMap copy = map;
		*out = std::move(copy);
		return Status::success();
	}
	std::vector<double> fs;
	std::vector<double> fp;
	fewest(s, p, tolerance * 0.9, &fs, &fp);
	TimeMap chosen;
	Status status = chosen.assign_finalized(fs, fp);
	if (!status.ok()) {
		return status;
	}
	if (quantum > 0.0) {
		const double per_second = std::round(1.0 / quantum);
		const std::size_t n = fs.size();
		std::vector<double> rs(fs);
		std::vector<double> rp(n);
		for (std::size_t i = 0; i < n; ++i) {
			rp[i] = rounded(fp[i], per_second);
			// Rounding a source time moves playback by the slope beside it.
			double steepest = 0.0;
			for (std::size_t k : {i - 1, i + 1}) {
				if (k < n && k != i) {
					const double ds = std::fabs(fs[k] - fs[i]);
					steepest = std::max(steepest, ds == 0.0 ? kInf : std::fabs(fp[k] - fp[i]) / ds);
				}
			}
			if (steepest * quantum <= tolerance * 0.05) {
				rs[i] = rounded(fs[i], per_second);
			}
		}
		// A hold's tuples round alike, so a hold stays one.
		for (std::size_t i = 1; i < n; ++i) {
			if (fs[i] == fs[i - 1]) {
				rs[i] = rs[i - 1];
			}
		}
		TimeMap shorter;
		if (shorter.assign_finalized(rs, rp).ok() && within(shorter, map, tolerance)) {
			*out = std::move(shorter);
			return Status::success();
		}
	}
	*out = std::move(chosen);
	return Status::success();
}

} // namespace dragimation
