#include "path_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace dragimation {

namespace {

// The arc of the point nearest to p on the segments beside sample j (of the
// rounded copy when p is nearer to it there).
double refine(const MotionPath &path, Vec3 p, std::size_t j, const std::vector<Vec3> *rounded) {
	const auto *points = &path.projection_points();
	if (rounded != nullptr) {
		const Vec3 d = p - (*points)[j];
		const Vec3 r = p - (*rounded)[j];
		if (dot(r, r) < dot(d, d)) {
			points = rounded;
		}
	}
	const auto &pts = *points;
	const auto &arcs = path.arcs();
	double best_arc = arcs[j];
	double best_d2 = dot(p - pts[j], p - pts[j]);
	const std::size_t lo = j > 0 ? j - 1 : 0;
	const std::size_t hi = std::min(j + 1, pts.size() - 1);
	for (std::size_t i = lo; i < hi; ++i) {
		const Vec3 d = pts[i + 1] - pts[i];
		const double dd = dot(d, d);
		const double u = dd > 0.0 ? std::clamp(dot(p - pts[i], d) / dd, 0.0, 1.0) : 0.0;
		const Vec3 q = pts[i] + d * u;
		const double d2 = dot(p - q, p - q);
		if (d2 < best_d2) {
			best_d2 = d2;
			best_arc = arcs[i] + (arcs[i + 1] - arcs[i]) * u;
		}
	}
	return best_arc;
}

} // namespace

Status check_fit_rounding(double pixels) {
	if (!(pixels >= 0.0 && pixels <= kMaxFitRounding)) {
		return Status::fail(Code::invalid_argument, "the fit rounding must be a length from 0 to 1e6");
	}
	return Status::success();
}

std::vector<double> fit_arcs(const MotionPath &path, const std::vector<Vec3> &cursors, const std::vector<double> &live, double band,
        const std::vector<Vec3> &rounded) {
	const std::size_t n = cursors.size();
	if (n != live.size() || n < 2 || path.size() < 2 || !(band >= 0.0) || !std::isfinite(band)) {
		return live;
	}
	for (std::size_t i = 0; i < n; ++i) {
		if (!is_finite(cursors[i]) || !std::isfinite(live[i])) {
			return live;
		}
	}
	const auto &pts = path.projection_points();
	const auto &arcs = path.arcs();
	const bool round = rounded.size() == pts.size();
	// Each event's band of samples [first, last].
	std::vector<std::size_t> first(n);
	std::vector<std::size_t> last(n);
	std::vector<bool> cut(n, false);
	std::vector<Vec3> off(n, Vec3{});
	std::size_t cells = 0;
	for (std::size_t i = 0; i < n; ++i) {
		const double lo = i == 0 ? live[0] : live[i] - band;
		const double hi = i == 0 ? live[0] : live[i] + band;
		first[i] = static_cast<std::size_t>(std::lower_bound(arcs.begin(), arcs.end(), lo) - arcs.begin());
		last[i] = static_cast<std::size_t>(std::upper_bound(arcs.begin(), arcs.end(), hi) - arcs.begin());
		first[i] = std::min(first[i], arcs.size() - 1);
		last[i] = std::max(first[i], std::min(last[i], arcs.size()) - (last[i] > 0 ? 1 : 0));
		if (i > 0) {
			// A band never starts before the previous one: the fit only goes forward.
			first[i] = std::max(first[i], first[i - 1]);
			last[i] = std::max(last[i], first[i]);
		}
		if (round) {
			double nearest = std::numeric_limits<double>::infinity();
			for (std::size_t j = first[i]; j <= last[i]; ++j) {
				const Vec3 d = cursors[i] - pts[j];
				if (dot(d, d) < nearest) {
					nearest = dot(d, d);
					off[i] = d;
				}
			}
		}
		cells += last[i] - first[i] + 1;
		if (cells > kMaxFitCells) {
			return live;
		}
	}
	if (round) {
		// A hand that cuts a corner stays off the path on one side for many
		// events; a shaking one scatters around it: an event is cutting when
		// the mean of its neighbours' offsets from the path is over kOnPath.
		for (std::size_t i = 1; i < n; ++i) {
			const std::size_t lo = i > kCutEvents ? i - kCutEvents : 1;
			const std::size_t hi = std::min(n - 1, i + kCutEvents);
			Vec3 sum{};
			for (std::size_t e = lo; e <= hi; ++e) {
				sum = sum + off[e];
			}
			const Vec3 mean = sum * (1.0 / static_cast<double>(hi - lo + 1));
			cut[i] = dot(mean, mean) > kOnPath * kOnPath;
		}
	}
	const double inf = std::numeric_limits<double>::infinity();
	// from[c]: the previous event's sample the best fit ending in cell c came from.
	std::vector<std::uint32_t> from(cells);
	std::vector<std::size_t> offset(n);
	std::vector<double> previous(1, 0.0);
	std::vector<double> current;
	std::size_t at = 0;
	for (std::size_t i = 0; i < n; ++i) {
		offset[i] = at;
		const std::size_t width = last[i] - first[i] + 1;
		current.assign(width, inf);
		// Prefix minimum of the previous row up to sample j.
		double best = inf;
		std::uint32_t best_j = 0;
		std::size_t k = 0; // next cell of the previous row to take in
		for (std::size_t w = 0; w < width; ++w) {
			const std::size_t j = first[i] + w;
			if (i == 0) {
				best = 0.0;
				best_j = static_cast<std::uint32_t>(j);
			} else {
				while (k < previous.size() && first[i - 1] + k <= j) {
					if (previous[k] < best) {
						best = previous[k];
						best_j = static_cast<std::uint32_t>(first[i - 1] + k);
					}
					++k;
				}
			}
			if (best < inf) {
				const Vec3 d = cursors[i] - pts[j];
				double d2 = dot(d, d);
				if (cut[i]) {
					const Vec3 r = cursors[i] - rounded[j];
					d2 = std::min(d2, dot(r, r));
				}
				current[w] = best + d2;
			}
			from[at + w] = best_j;
		}
		at += width;
		previous.swap(current);
	}
	// The best end, then back along where each cell came from.
	std::size_t j = first[n - 1];
	double best = inf;
	for (std::size_t w = 0; w < previous.size(); ++w) {
		if (previous[w] < best) {
			best = previous[w];
			j = first[n - 1] + w;
		}
	}
	if (!(best < inf)) {
		return live;
	}
	std::vector<std::size_t> chosen(n);
	for (std::size_t i = n; i-- > 0;) {
		chosen[i] = j;
		j = from[offset[i] + (j - first[i])];
	}
	// Refined, an event may fall a little behind the one before (noise): the
	// caller fits the result to a non-decreasing one.
	std::vector<double> out(n);
	out[0] = live[0];
	for (std::size_t i = 1; i < n; ++i) {
		out[i] = refine(path, cursors[i], chosen[i], cut[i] ? &rounded : nullptr);
	}
	return out;
}

} // namespace dragimation
