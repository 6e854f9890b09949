// The drag projector against a brute-force reference written here, on random
// paths that loop and cross themselves and random hands that shake, pause,
// turn back and jump. The reference knows only what the header promises:
// the branch is where eq. 1 (plus the direction term) is lowest over the
// whole path ahead of the active point, the answer is where a walk downhill
// in Euclidean distance from there stops, never behind the active point; the
// raw projection is the closest point in the hysteresis window behind it.
// It scans every segment, each by golden-section search, and walks downhill
// on a fine grid: nothing of the projector's own search is reused.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "core/drag_projector.h"
#include "portable_random.h"

namespace dragimation {
namespace {

// The header's kDirectionSpan: the cursor's direction is that of the last
// 12 px of its motion.
constexpr double kSpan = 12.0;
// Where two branches' eq. 1 differ by less than this (relative), either is
// the right answer.
constexpr double kTie = 1e-9;
// The header's kLevel: a segment of the projection points no longer than
// this is level ground to the slide.
constexpr double kLevel = 1e-9;

// The minimum of a function convex on [lo, hi], by golden-section search.
template <class F> double golden_min(F f, double lo, double hi) {
	const double r = (std::sqrt(5.0) - 1.0) / 2.0;
	double a = lo;
	double b = hi;
	double c = b - r * (b - a);
	double d = a + r * (b - a);
	double fc = f(c);
	double fd = f(d);
	for (int i = 0; i < 90 && b - a > 1e-13 * (1.0 + std::abs(a)); ++i) {
		if (fc < fd) {
			b = d;
			d = c;
			fd = fc;
			c = b - r * (b - a);
			fc = f(c);
		} else {
			a = c;
			c = d;
			fc = fd;
			d = a + r * (b - a);
			fd = f(d);
		}
	}
	// The ends too: the minimum of a clamped quadratic is often at one.
	double best = 0.5 * (a + b);
	for (double s : {lo, hi}) {
		if (f(s) < f(best)) {
			best = s;
		}
	}
	return best;
}

class Reference {
public:
	Reference(const MotionPath &path, double k, double weight) : path_(path), k_(k), weight_(weight) {}

	void begin(Vec3 press) { trail_ = press; }

	// The sample interval holding arc s (clamped to the path).
	std::size_t interval(double s) const {
		const auto &arcs = path_.arcs();
		std::size_t lo = 0;
		std::size_t hi = arcs.size() - 1;
		while (hi - lo > 1) {
			const std::size_t mid = (lo + hi) / 2;
			(arcs[mid] <= s ? lo : hi) = mid;
		}
		return lo;
	}

	// The projection point at arc s.
	Vec3 point(double s) const {
		const auto &arcs = path_.arcs();
		const auto &pts = path_.projection_points();
		const std::size_t i = interval(s);
		const double u = std::clamp((s - arcs[i]) / (arcs[i + 1] - arcs[i]), 0.0, 1.0);
		return pts[i] + (pts[i + 1] - pts[i]) * u;
	}

	double time(double s) const {
		const auto &arcs = path_.arcs();
		const auto &times = path_.times();
		const std::size_t i = interval(s);
		const double u = std::clamp((s - arcs[i]) / (arcs[i + 1] - arcs[i]), 0.0, 1.0);
		return times[i] + (times[i + 1] - times[i]) * u;
	}

	double dist2(Vec3 p, double s) const {
		const Vec3 d = p - point(s);
		return dot(d, d);
	}

	// The cursor's direction: a trail pulled behind it on a string kSpan
	// long; none until the cursor is that far from it.
	Vec3 heading(Vec3 p) {
		const double d = length(p - trail_);
		if (d > kSpan) {
			trail_ = p + (trail_ - p) * (kSpan / d);
		}
		if (weight_ <= 0.0 || d < kSpan) {
			return {};
		}
		return (p - trail_) * (1.0 / kSpan);
	}

	// Every acceptable answer for a cursor at p with the active point at
	// from: the downhill walk from each minimum of eq. 1 tied for lowest.
	std::vector<double> answers(Vec3 p, double from, Vec3 heading) const {
		const auto &arcs = path_.arcs();
		const auto &pts = path_.projection_points();
		struct Minimum {
			double d;
			double arc;
			bool edge;
		};
		std::vector<Minimum> minima; // one per segment
		double lowest = HUGE_VAL;
		// An active point on a vertex lies on the segment ending there as much
		// as on the one starting there, and the direction term, one a segment,
		// differs between them: the branch with that segment and the one
		// without are both right.
		double lowest_ahead = HUGE_VAL;
		for (std::size_t i = 0; i + 1 < arcs.size(); ++i) {
			const double lo = std::max(arcs[i], from);
			const double hi = arcs[i + 1];
			// D is at least k^2 times the arc distance squared: a segment
			// starting further ahead than that cannot be lowest.
			if (lo > hi || !(hi > arcs[i]) || k_ * k_ * (lo - from) * (lo - from) > lowest * (1.0 + 2.0 * kTie) + kTie) {
				continue;
			}
			double penalty = 0.0;
			const double seg_len = length(pts[i + 1] - pts[i]);
			if (weight_ > 0.0 && seg_len > 0.0) {
				const double along = dot(heading, pts[i + 1] - pts[i]) / seg_len;
				penalty = weight_ * weight_ * 0.5 * (1.0 - along) * dot(heading, heading);
			}
			const auto eq1 = [&](double s) {
				const Vec3 q = pts[i] + (pts[i + 1] - pts[i]) * ((s - arcs[i]) / (arcs[i + 1] - arcs[i]));
				return dot(p - q, p - q) + k_ * k_ * (s - from) * (s - from) + penalty;
			};
			const double s = golden_min(eq1, lo, hi);
			minima.push_back({eq1(s), s, !(hi > lo)});
			lowest = std::min(lowest, minima.back().d);
			if (!minima.back().edge) {
				lowest_ahead = std::min(lowest_ahead, minima.back().d);
			}
		}
		std::vector<double> out;
		for (const auto &m : minima) {
			if (m.d <= lowest + kTie * (1.0 + lowest) || (!m.edge && m.d <= lowest_ahead + kTie * (1.0 + lowest_ahead))) {
				out.push_back(descend(p, m.arc, from));
			}
		}
		return out;
	}

	// Walks downhill in Euclidean distance from s, forward first, never
	// behind from nor past the end. Along one segment the squared distance
	// is a quadratic in arc length, so the walk either crosses a segment to
	// its far end or stops at its lowest point inside it (a fixed grid would
	// step over a dip narrower than its step, and the walk with it). A
	// segment of no length (kLevel) on the projection points is level
	// ground: the walk crosses it while the path beyond goes further down.
	double descend(Vec3 p, double s, double from) const {
		const auto &arcs = path_.arcs();
		const auto &pts = path_.projection_points();
		const std::size_t segments = arcs.size() - 1;
		double best = s;
		double f = dist2(p, s);
		for (const int direction : {1, -1}) {
			double at = s;
			bool moved = false;
			for (;;) {
				// The segment the walk goes along from at, and its far end.
				std::size_t i = 0;
				bool found = false;
				for (std::size_t j = 0; j < segments; ++j) {
					const bool holds = direction > 0 ? arcs[j] <= at && at < arcs[j + 1] : arcs[j] < at && at <= arcs[j + 1];
					if (holds) {
						i = j;
						found = true;
						break;
					}
				}
				if (!found) {
					break;
				}
				const double far = direction > 0 ? arcs[i + 1] : std::max(arcs[i], from);
				if (direction < 0 && !(far < at)) {
					break;
				}
				const Vec3 d = pts[i + 1] - pts[i];
				if (dot(d, d) <= kLevel * kLevel) {
					at = far;
					continue;
				}
				const auto g = [&](double x) { return dist2(p, x); };
				const double m = direction > 0 ? golden_min(g, at, far) : golden_min(g, far, at);
				const double fm = dist2(p, m);
				// A lowest point this close to the end is one golden-section
				// search cannot tell from the end (the distance is flat at its
				// minimum): the walk tries the next segment from there.
				const bool at_end = std::abs(m - far) < 1e-9 * (1.0 + far);
				// Lower by more than rounding, or the walk has not moved.
				if (fm < f - 1e-13 * (1.0 + f)) {
					best = m;
					f = fm;
					moved = true;
				} else if (!at_end) {
					break;
				}
				if (!at_end) {
					break;
				}
				at = far;
			}
			if (moved) {
				break;
			}
		}
		return best;
	}

	// Whether a and b are the same answer: the same arc, or the two ends of a
	// stretch equally far from p everywhere (where smoothed projection points
	// coincide, or too far off for double precision to tell).
	bool same_answer(Vec3 p, double a, double b) const {
		if (std::abs(a - b) < 1e-6) {
			return true;
		}
		const double f = dist2(p, a);
		for (int i = 1; i <= 16; ++i) {
			if (std::abs(dist2(p, a + (b - a) * i / 16.0) - f) > 1e-11 * (1.0 + f)) {
				return false;
			}
		}
		return true;
	}

	// The closest point to p between arc - hysteresis and arc: its squared distance.
	double raw_dist2(Vec3 p, double arc, double hysteresis) const {
		const auto &arcs = path_.arcs();
		const double lo = std::max(0.0, arc - hysteresis);
		double best = dist2(p, arc);
		for (std::size_t i = 0; i + 1 < arcs.size(); ++i) {
			const double a = std::max(arcs[i], lo);
			const double b = std::min(arcs[i + 1], arc);
			if (a <= b) {
				const double s = golden_min([&](double x) { return dist2(p, x); }, a, b);
				best = std::min(best, dist2(p, s));
			}
		}
		return best;
	}

private:
	const MotionPath &path_;
	double k_;
	double weight_;
	Vec3 trail_{};
};

// A random closed-ish curve of a few harmonics: it loops, folds and crosses
// itself; its pace eases in and out.
MotionPath random_path(testing::PortableRandom &rng, double spacing, double sigma) {
	double ax[3], ay[3], px[3], py[3];
	int fx[3], fy[3];
	for (int h = 0; h < 3; ++h) {
		ax[h] = rng.uniform(20.0, 90.0) / (h + 1);
		ay[h] = rng.uniform(20.0, 90.0) / (h + 1);
		px[h] = rng.uniform(0.0, 6.283185307179586);
		py[h] = rng.uniform(0.0, 6.283185307179586);
		fx[h] = rng.integer(1, 3);
		fy[h] = rng.integer(1, 3);
	}
	std::vector<double> times;
	std::vector<Vec3> points;
	const int n = 400;
	for (int i = 0; i <= n; ++i) {
		const double u = static_cast<double>(i) / n;
		const double t = u - 0.12 * std::sin(6.283185307179586 * u); // eases
		Vec3 q{200.0, 200.0, 0.0};
		for (int h = 0; h < 3; ++h) {
			q.x += ax[h] * std::cos(fx[h] * 6.283185307179586 * u + px[h]);
			q.y += ay[h] * std::sin(fy[h] * 6.283185307179586 * u + py[h]);
		}
		times.push_back(2.0 * t);
		points.push_back(q);
	}
	MotionPath path;
	EXPECT_TRUE(path.build(times, points, spacing, sigma).ok());
	return path;
}

// A hand acting along the path: its own pace, shaking, pausing, sometimes
// turning back a little, now and then jumping across to another branch.
std::vector<Vec3> random_hand(testing::PortableRandom &rng, const Reference &ref, double length, double start, double shake, int events) {
	std::vector<Vec3> cursors;
	double s = start;
	for (int e = 0; e < events; ++e) {
		const double roll = rng.unit();
		if (roll < 0.1) {
			s -= 4.0 * rng.unit(); // back a little
		} else if (roll > 0.2) {
			s += 7.0 * rng.unit();
		}
		s = std::clamp(s, 0.0, length);
		Vec3 c = ref.point(s);
		c.x += rng.normal(shake);
		c.y += rng.normal(shake);
		if (rng.unit() < 0.03) {
			c = ref.point(length * rng.unit()); // a jump anywhere
		}
		cursors.push_back(c);
	}
	return cursors;
}

struct Setting {
	double k;
	double hysteresis;
	double weight;
	double sigma;
};

// Runs one drag and counts the events where the projector and the
// reference disagree; the first such is described in first.
int disagreements(const MotionPath &path, const Setting &set, const std::vector<Vec3> &cursors, double start, std::string *first) {
	DragProjector projector;
	projector.set_path(&path);
	EXPECT_TRUE(projector.set_k(set.k).ok());
	EXPECT_TRUE(projector.set_hysteresis(set.hysteresis).ok());
	EXPECT_TRUE(projector.set_direction_weight(set.weight).ok());
	Reference ref(path, set.k, set.weight);
	const Vec3 press = ref.point(start);
	EXPECT_TRUE(projector.begin(press, 1.0, start).ok());
	ref.begin(press);
	int bad = 0;
	for (std::size_t e = 0; e < cursors.size(); ++e) {
		const Vec3 p = cursors[e];
		const double from = projector.active_arc();
		const Vec3 heading = ref.heading(p);
		const Projection r = projector.move(p);
		std::ostringstream why;
		const std::vector<double> answers = ref.answers(p, from, heading);
		bool agrees = false;
		for (double a : answers) {
			agrees = agrees || ref.same_answer(p, a, r.arc);
		}
		if (!agrees) {
			why.precision(12);
			why << "arc " << r.arc << " (" << ref.dist2(p, r.arc) << " px^2), the reference " << answers.front() << " ("
			    << ref.dist2(p, answers.front()) << " px^2) of " << answers.size();
		} else if (r.moved != (r.arc > from)) {
			why << "moved says " << r.moved << " for " << from << " -> " << r.arc;
		} else if (std::abs(r.time - ref.time(r.arc)) > 1e-9) {
			why << "time " << r.time << " at arc " << r.arc << ", the path's " << ref.time(r.arc);
		} else if (!(path.arcs()[r.segment] <= r.arc + 1e-9 && r.arc <= path.arcs()[r.segment + 1] + 1e-9)) {
			why << "segment " << r.segment << " does not hold arc " << r.arc;
		} else if (!(r.raw_arc <= r.arc && r.raw_arc >= std::max(0.0, r.arc - set.hysteresis) - 1e-9)) {
			why << "raw arc " << r.raw_arc << " outside the window behind " << r.arc;
		} else if (ref.dist2(p, r.raw_arc) > ref.raw_dist2(p, r.arc, set.hysteresis) * (1.0 + 1e-9) + 1e-9) {
			why << "raw arc " << r.raw_arc << " is not the closest in the window: " << std::sqrt(ref.dist2(p, r.raw_arc)) << " px, not "
			    << std::sqrt(ref.raw_dist2(p, r.arc, set.hysteresis));
		} else if (std::abs(r.raw_time - ref.time(r.raw_arc)) > 1e-9) {
			why << "raw time " << r.raw_time << " at raw arc " << r.raw_arc;
		}
		if (!why.str().empty()) {
			if (bad == 0) {
				std::ostringstream where;
				where << "event " << e << " at (" << p.x << ", " << p.y << ") from arc " << from << ": " << why.str();
				*first = where.str();
			}
			++bad;
		}
	}
	return bad;
}

TEST(DragProjectorProperty, AgreesWithABruteForceScanOnRandomPathsAndHands) {
	testing::PortableRandom rng(2012);
	const Setting settings[] = {
	        {0.5, 24.0, 0.0, 0.0},  // the defaults
	        {0.0, 24.0, 0.0, 0.0},  // Euclidean only: a full scan
	        {1.0, 8.0, 0.0, 0.0},   // the paper's slur
	        {0.5, 24.0, 40.0, 0.0}, // the direction term on
	        {0.25, 0.0, 12.0, 0.0}, // no hysteresis window
	        {2.0, 60.0, 25.0, 3.0}, // smoothed projection points
	};
	int drags = 0;
	for (const Setting &set : settings) {
		for (int trial = 0; trial < 3; ++trial) {
			// Segments shorter than a pixel in one drag of three.
			const MotionPath path = random_path(rng, trial == 2 ? 0.6 + 0.3 * rng.unit() : 1.5 + 2.0 * rng.unit(), set.sigma);
			const Reference ref(path, set.k, set.weight);
			const double start = trial == 0 ? 0.0 : path.length() * 0.5 * rng.unit();
			const std::vector<Vec3> cursors = random_hand(rng, ref, path.length(), start, 3.0 * rng.unit(), 70);
			std::string first;
			const int bad = disagreements(path, set, cursors, start, &first);
			EXPECT_EQ(bad, 0) << "k " << set.k << ", hysteresis " << set.hysteresis << ", direction " << set.weight << ", sigma "
			                  << set.sigma << ", trial " << trial << ": " << first;
			++drags;
		}
	}
	EXPECT_EQ(drags, 18);
}

// The direction term decides a hand that turns back on a path folding onto
// itself: the reference and the projector agree event by event, and the
// term is what takes the drag onto the way back (without it, it stays).
TEST(DragProjectorProperty, AFoldedPathAgreesWithTheReferenceBothWays) {
	std::vector<double> times;
	std::vector<Vec3> points;
	for (int i = 0; i <= 240; ++i) {
		const double x = i <= 120 ? i : 240 - i;
		times.push_back(i / 120.0);
		points.push_back({x, i <= 120 ? 0.0 : 3.0, 0.0});
	}
	MotionPath path;
	ASSERT_TRUE(path.build(times, points, 1.0, 0.0).ok());
	std::vector<Vec3> cursors;
	for (int x = 1; x <= 100; ++x) {
		cursors.push_back({static_cast<double>(x), 0.5, 0.0});
	}
	for (int x = 99; x >= 40; --x) {
		cursors.push_back({static_cast<double>(x), 2.0, 0.0});
	}
	std::size_t turned_with = 0;
	std::size_t turned_without = 0;
	for (const double weight : {0.0, 30.0}) {
		std::string first;
		EXPECT_EQ(disagreements(path, {0.5, 24.0, weight, 0.0}, cursors, 0.0, &first), 0) << "direction " << weight << ": " << first;
		DragProjector p;
		p.set_path(&path);
		p.set_direction_weight(weight);
		ASSERT_TRUE(p.begin({0, 0, 0}, 1.0, 0.0).ok());
		std::size_t back = 0; // the first event on the way back
		for (std::size_t e = 0; e < cursors.size(); ++e) {
			if (p.move(cursors[e]).arc > 121.0 && back == 0) {
				back = e;
			}
		}
		(weight > 0.0 ? turned_with : turned_without) = back;
	}
	EXPECT_GT(turned_with, 100u);
	EXPECT_LT(turned_with + 10, turned_without) << "the direction term takes the turn sooner";
}

} // namespace
} // namespace dragimation
