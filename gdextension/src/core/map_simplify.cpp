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

// The indices of b's tuples beside every source time (a tuple of a or of b)
// where a and b are more than tolerance apart; empty when none is.
std::vector<std::size_t> apart(const TimeMap &a, const TimeMap &b, double tolerance) {
	std::vector<std::size_t> out;
	const std::vector<double> &bs = b.source();
	for (const TimeMap *m : {&a, &b}) {
		for (double x : m->source()) {
			if (!(std::fabs(a.playback_at(x) - b.playback_at(x)) <= tolerance)) {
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
		// Every tuple rounded to quantum (a hold's source time excepted);
		// where that takes the result out of tolerance (or out of order),
		// the source times beside it are rounded a hundred times finer,
		// then ten thousand times, then those tuples are kept exact, until
		// none is out (at worst every tuple is exact: chosen).
		constexpr int kExact = 3;
		const double per_second = std::round(1.0 / quantum);
		const std::size_t n = fs.size();
		std::vector<int> level(n, 0);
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
			const double per = per_second * std::pow(100.0, level[i]);
			rs[i] = hold ? fs[i] : rounded(fs[i], per);
			rp[i] = rounded(fp[i], per_second);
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
	}
	*out = std::move(chosen);
	return Status::success();
}

} // namespace dragimation
