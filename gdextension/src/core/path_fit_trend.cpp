#include "path_fit_trend.h"

#include <algorithm>
#include <cmath>

namespace dragimation {

namespace {

// ADMM (the l1 term split off as z = D x) stops when both residuals are this
// small per event (seconds of source time), or after kMaxIterations.
constexpr double kTolerance = 1e-4;
constexpr int kMaxIterations = 2000;
// ADMM's step rho, as a multiple of lambda: at rho = lambda (the textbook
// choice) a drag of 500 events took 2000 iterations and more; at 30 it
// converges in about 100 to the same result.
constexpr double kRhoPerLambda = 30.0;
// The path's speed at an event is measured over this many samples either side.
constexpr std::size_t kSpeedSamples = 3;
// An interval between events longer than this many usual ones is a rest
// (rests_and_stalls.gd's REST_PERIODS), if it is also longer than
// kRestSeconds (its REST_SECONDS): a fast pointer that sends nothing while
// the hand crosses a pixel has not rested.
constexpr double kRestGaps = 2.5;
constexpr double kRestSeconds = 0.02;
// Events a second at which the hand's timing is read (acted_map.gd's
// HAND_PERIOD): the stopping limit sums over the events, so a pointer faster
// than this would stop the filter before it has filtered; the limit shrinks
// with the events' spacing below it.
constexpr double kHandRate = 120.0;

// The pentadiagonal matrix I + rho D^T D (D's rows a, b, c), factored once
// (Cholesky, band 2).
class Banded {
public:
	Banded(const std::vector<double> &a, const std::vector<double> &b, const std::vector<double> &c, double rho) {
		const std::size_t n = a.size() + 2;
		std::vector<double> d0(n, 1.0);
		std::vector<double> d1(n, 0.0);
		std::vector<double> d2(n, 0.0);
		for (std::size_t k = 0; k < a.size(); ++k) {
			const double v[3] = {a[k], b[k], c[k]};
			for (std::size_t p = 0; p < 3; ++p) {
				d0[k + p] += rho * v[p] * v[p];
			}
			d1[k] += rho * v[0] * v[1];
			d1[k + 1] += rho * v[1] * v[2];
			d2[k] += rho * v[0] * v[2];
		}
		l0_.assign(n, 0.0);
		l1_.assign(n, 0.0);
		l2_.assign(n, 0.0);
		for (std::size_t i = 0; i < n; ++i) {
			if (i >= 2) {
				l2_[i] = d2[i - 2] / l0_[i - 2];
			}
			if (i >= 1) {
				l1_[i] = (d1[i - 1] - (i >= 2 ? l2_[i] * l1_[i - 1] : 0.0)) / l0_[i - 1];
			}
			l0_[i] = std::sqrt(d0[i] - l1_[i] * l1_[i] - l2_[i] * l2_[i]);
		}
	}

	// Solves in place.
	void solve(std::vector<double> &x) const {
		const std::size_t n = x.size();
		for (std::size_t i = 0; i < n; ++i) {
			double v = x[i];
			if (i >= 1) {
				v -= l1_[i] * x[i - 1];
			}
			if (i >= 2) {
				v -= l2_[i] * x[i - 2];
			}
			x[i] = v / l0_[i];
		}
		for (std::size_t i = n; i-- > 0;) {
			double v = x[i];
			if (i + 1 < n) {
				v -= l1_[i + 1] * x[i + 1];
			}
			if (i + 2 < n) {
				v -= l2_[i + 2] * x[i + 2];
			}
			x[i] = v / l0_[i];
		}
	}

private:
	std::vector<double> l0_;
	std::vector<double> l1_;
	std::vector<double> l2_;
};

double median(std::vector<double> values) {
	const auto mid = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
	std::nth_element(values.begin(), mid, values.end());
	return *mid;
}

} // namespace

double jitter_variance(const std::vector<Vec3> &cursors) {
	if (cursors.size() < 3) {
		return 0.0;
	}
	std::vector<double> squares;
	squares.reserve(cursors.size());
	for (std::size_t i = 1; i + 1 < cursors.size(); ++i) {
		const Vec3 d = cursors[i + 1] - cursors[i] * 2.0 + cursors[i - 1];
		if (!is_finite(d)) {
			return 0.0;
		}
		squares.push_back(dot(d, d));
	}
	// White jitter of variance v per axis: a second difference has 6 v per
	// axis, its squared length over two axes is 6 v times a chi-square of
	// two degrees, whose median is 2 ln 2.
	return median(std::move(squares)) / (6.0 * 2.0 * std::log(2.0));
}

std::vector<double> trend_filter(const std::vector<double> &t, const std::vector<double> &y, double lambda) {
	const std::size_t m = y.size();
	if (m != t.size() || m < 4 || m > kMaxTrendEvents || !(lambda > 0.0) || !std::isfinite(lambda)) {
		return y;
	}
	for (std::size_t i = 0; i < m; ++i) {
		if (!std::isfinite(t[i]) || !std::isfinite(y[i]) || (i > 0 && !(t[i] > t[i - 1]))) {
			return y;
		}
	}
	std::vector<double> gaps;
	gaps.reserve(m);
	for (std::size_t i = 0; i + 1 < m; ++i) {
		gaps.push_back(t[i + 1] - t[i]);
	}
	// D x = change of slope * typical gap, so the problem's scale does not
	// depend on the event rate.
	const double typical = median(gaps);
	std::vector<double> a(m - 2);
	std::vector<double> b(m - 2);
	std::vector<double> c(m - 2);
	for (std::size_t k = 0; k + 2 < m; ++k) {
		a[k] = typical / gaps[k];
		c[k] = typical / gaps[k + 1];
		b[k] = -(a[k] + c[k]);
	}
	const double scaled = lambda / typical;
	const double rho = kRhoPerLambda * scaled;
	const double threshold = scaled / rho;
	const Banded system(a, b, c, rho);
	std::vector<double> x(y);
	std::vector<double> z(m - 2, 0.0);
	std::vector<double> u(m - 2, 0.0);
	std::vector<double> rhs(m);
	const double limit = kTolerance * std::sqrt(static_cast<double>(m)) * std::min(1.0, typical * kHandRate);
	for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
		rhs = y;
		for (std::size_t k = 0; k + 2 < m; ++k) {
			const double v = rho * (z[k] - u[k]);
			rhs[k] += a[k] * v;
			rhs[k + 1] += b[k] * v;
			rhs[k + 2] += c[k] * v;
		}
		system.solve(rhs);
		x.swap(rhs);
		double primal = 0.0;
		double dual = 0.0;
		for (std::size_t k = 0; k + 2 < m; ++k) {
			const double dx = a[k] * x[k] + b[k] * x[k + 1] + c[k] * x[k + 2];
			const double v = dx + u[k];
			const double shrunk = v > threshold ? v - threshold : (v < -threshold ? v + threshold : 0.0);
			primal += (dx - shrunk) * (dx - shrunk);
			dual += (shrunk - z[k]) * (shrunk - z[k]);
			z[k] = shrunk;
			u[k] = v - shrunk;
		}
		// The dual residual is rho |D^T (z - z_before)|, at most 4 rho |z - z_before|.
		if (std::sqrt(primal) < limit && 4.0 * rho * std::sqrt(dual) < limit) {
			break;
		}
	}
	return x;
}

std::vector<double> trend_times(const MotionPath &path, const std::vector<double> &event_times, const std::vector<double> &arcs,
        double stiffness, double variance) {
	std::vector<double> out;
	out.reserve(arcs.size());
	for (const double a : arcs) {
		out.push_back(path.time_at(a));
	}
	const std::size_t n = arcs.size();
	const double jitter = variance - kSteadyVariance;
	if (n != event_times.size() || n < 5 || path.size() < 2 || !(stiffness > 0.0) || !std::isfinite(stiffness) || !(jitter > 0.0) ||
	        !std::isfinite(jitter)) {
		return out;
	}
	for (std::size_t i = 0; i < n; ++i) {
		if (!std::isfinite(arcs[i]) || !std::isfinite(event_times[i])) {
			return out;
		}
	}
	// The path's typical speed (px per second of source time) where the
	// events were, over a few samples either side: a jitter of v px^2 is v /
	// speed^2 s^2 of source time.
	const auto &samples = path.arcs();
	const auto &times = path.times();
	std::vector<double> speeds;
	speeds.reserve(n);
	for (std::size_t i = 1; i < n; ++i) {
		const std::size_t j = path.segment_at(arcs[i]);
		const std::size_t lo = j >= kSpeedSamples ? j - kSpeedSamples : 0;
		const std::size_t hi = std::min(samples.size() - 1, j + 1 + kSpeedSamples);
		const double dt = times[hi] - times[lo];
		speeds.push_back(dt > 0.0 ? (samples[hi] - samples[lo]) / dt : 0.0);
	}
	const double speed = median(std::move(speeds));
	if (!(speed > 0.0) || !std::isfinite(speed)) {
		return out;
	}
	const double lambda = stiffness * jitter / (speed * speed);
	std::vector<double> gaps;
	gaps.reserve(n);
	for (std::size_t i = 1; i + 1 < n; ++i) {
		gaps.push_back(event_times[i + 1] - event_times[i]);
	}
	const double usual = median(std::move(gaps));
	// A rest (an interval of several usual ones: no events while the hand
	// stood still) ends a stretch: each stretch is filtered on its own, so a
	// stop and a start stay as sharp as they were. The press and the drag's
	// last event keep their times.
	std::size_t begin = 1;
	for (std::size_t i = 2; i <= n; ++i) {
		if (i < n && !(event_times[i] - event_times[i - 1] > std::max(kRestGaps * usual, kRestSeconds))) {
			continue;
		}
		const std::size_t end = i == n ? n - 1 : i;
		if (end > begin) {
			const auto from = static_cast<std::ptrdiff_t>(begin);
			const auto to = static_cast<std::ptrdiff_t>(end);
			const std::vector<double> x = trend_filter(std::vector<double>(event_times.begin() + from, event_times.begin() + to),
			        std::vector<double>(out.begin() + from, out.begin() + to), lambda);
			for (std::size_t k = 0; k < x.size(); ++k) {
				out[begin + k] = std::clamp(x[k], path.start_time(), path.end_time());
			}
		}
		begin = i;
	}
	return out;
}

} // namespace dragimation
