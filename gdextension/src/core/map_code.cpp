#include "map_code.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>

namespace dragimation {

namespace {

// Probabilities of a 0 in 1/4096ths, adapting by a sixteenth of the way
// each time: a kept timing holds a few thousand times, too few for the slow
// adaptation of general-purpose coders to pay off.
constexpr int kProbBits = 12;
constexpr std::uint32_t kOne = 1u << kProbBits;
constexpr int kAdapt = 4;
constexpr std::uint32_t kTop = 1u << 24;
constexpr double kFiner = 10.0;
constexpr double kLargestGridded = 1e6;
// Kinds: 0 .. kCodedGrids - 1 a grid, then these two; the kind before the
// first time is kStart.
constexpr int kRepeat = kCodedGrids;
constexpr int kRaw = kCodedGrids + 1;
constexpr int kStart = 7;
constexpr int kKindBits = 3;
// A number's length in bits (0 to 64) in seven bits; its first bits after
// the leading 1 in a tree of their own for each length, so the differences
// that recur are learnt as they are; the rest one context a place.
constexpr int kLengthBits = 7;
constexpr int kMostLength = 64;
constexpr int kTreeBits = 6;
// Contexts of numbers: a grid's or raw, of source or playback.
constexpr int kNumberKinds = kCodedGrids + 1;
// Each tuple takes at least its two kinds and its playback's length, a
// dozen decisions of at least -log2(1 - 15/4096) bits each: a stream of b
// bytes holds fewer than 128 b tuples.
constexpr std::size_t kMostTuplesPerByte = 128;
// A kept timing is simplified, so no more than this many tuples (a pointer
// at 1000 Hz for four and a half hours): a hostile count with a stream of
// repeated bytes, which codes a time in a twentieth of a bit, is refused
// before it takes gigabytes.
constexpr std::size_t kMostTuples = std::size_t{1} << 24;
// What a decode sets aside at first; more as the tuples come.
constexpr std::size_t kFirstReserve = std::size_t{1} << 16;
// The coder writes its first byte 0, and flushes five bytes.
constexpr int kFlushBytes = 5;

struct Number {
	std::uint16_t length[1 << kLengthBits];
	std::uint16_t tree[kMostLength + 1][1 << kTreeBits];
	std::uint16_t low[kMostLength + 1][kMostLength];
};

struct Model {
	std::uint16_t kind[2][kStart + 1][1 << kKindBits];
	Number number[2][kNumberKinds];
	Model() {
		std::uint16_t *all = &kind[0][0][0];
		const std::size_t n = (sizeof kind + sizeof number) / sizeof(std::uint16_t);
		static_assert(sizeof(Model) == sizeof kind + sizeof number, "a Model is its probabilities");
		for (std::size_t i = 0; i < n; ++i) {
			all[i] = static_cast<std::uint16_t>(kOne / 2);
		}
	}
};

void adapt(std::uint16_t *p, int bit) {
	if (bit == 0) {
		*p = static_cast<std::uint16_t>(*p + ((kOne - *p) >> kAdapt));
	} else {
		*p = static_cast<std::uint16_t>(*p - (*p >> kAdapt));
	}
}

class Encoder {
public:
	void bit(std::uint16_t *p, int b) {
		const std::uint32_t bound = (range >> kProbBits) * *p;
		if (b == 0) {
			range = bound;
		} else {
			low += bound;
			range -= bound;
		}
		adapt(p, b);
		while (range < kTop) {
			range <<= 8;
			shift_low();
		}
	}
	std::string finish() {
		for (int i = 0; i < kFlushBytes; ++i) {
			shift_low();
		}
		return std::move(out);
	}

private:
	void shift_low() {
		if (static_cast<std::uint32_t>(low) < 0xFF000000u || (low >> 32) != 0) {
			const std::uint8_t carry = static_cast<std::uint8_t>(low >> 32);
			std::uint8_t pending = cache;
			do {
				out.push_back(static_cast<char>(static_cast<std::uint8_t>(pending + carry)));
				pending = 0xFF;
			} while (--cache_size != 0);
			cache = static_cast<std::uint8_t>(low >> 24);
		}
		++cache_size;
		low = (low & 0x00FFFFFFu) << 8;
	}
	std::uint64_t low = 0;
	std::uint32_t range = 0xFFFFFFFFu;
	std::uint8_t cache = 0;
	std::uint64_t cache_size = 1;
	std::string out;
};

class Decoder {
public:
	explicit Decoder(const std::string &stream) : in(stream) {
		ok = !in.empty() && in[0] == 0;
		for (int i = 0; i < kFlushBytes; ++i) {
			code = (code << 8) | next();
		}
	}
	int bit(std::uint16_t *p) {
		const std::uint32_t bound = (range >> kProbBits) * *p;
		int b = 0;
		if (code < bound) {
			range = bound;
		} else {
			code -= bound;
			range -= bound;
			b = 1;
		}
		adapt(p, b);
		while (range < kTop) {
			range <<= 8;
			code = (code << 8) | next();
		}
		return b;
	}
	// Every byte read, none past the end, the first 0.
	bool whole() const { return ok && at == in.size(); }
	bool good() const { return ok; }

private:
	std::uint32_t next() {
		if (at >= in.size()) {
			ok = false;
			return 0;
		}
		return static_cast<unsigned char>(in[at++]);
	}
	const std::string &in;
	std::size_t at = 0;
	std::uint32_t code = 0;
	std::uint32_t range = 0xFFFFFFFFu;
	bool ok = true;
};

template <class Coder> void tree_code(Coder *c, std::uint16_t *probs, int bits, std::uint32_t value) {
	std::uint32_t m = 1;
	for (int i = bits - 1; i >= 0; --i) {
		const int b = static_cast<int>((value >> i) & 1u);
		c->bit(&probs[m], b);
		m = (m << 1) | static_cast<std::uint32_t>(b);
	}
}

std::uint32_t tree_decode(Decoder *d, std::uint16_t *probs, int bits) {
	std::uint32_t m = 1;
	for (int i = 0; i < bits; ++i) {
		m = (m << 1) | static_cast<std::uint32_t>(d->bit(&probs[m]));
	}
	return m - (1u << bits);
}

void code_number(Encoder *e, Number *n, std::uint64_t v) {
	int length = 0;
	while (length < kMostLength && (v >> length) != 0) {
		++length;
	}
	tree_code(e, n->length, kLengthBits, static_cast<std::uint32_t>(length));
	if (length < 2) {
		return;
	}
	const int rest = length - 1;
	const int top = rest < kTreeBits ? rest : kTreeBits;
	tree_code(e, n->tree[length], top, static_cast<std::uint32_t>((v >> (rest - top)) & ((1u << top) - 1)));
	for (int i = rest - top - 1; i >= 0; --i) {
		e->bit(&n->low[length][i], static_cast<int>((v >> i) & 1u));
	}
}

// False when the length read is none.
bool decode_number(Decoder *d, Number *n, std::uint64_t *v) {
	const int length = static_cast<int>(tree_decode(d, n->length, kLengthBits));
	if (length > kMostLength) {
		return false;
	}
	if (length < 2) {
		*v = static_cast<std::uint64_t>(length);
		return true;
	}
	const int rest = length - 1;
	const int top = rest < kTreeBits ? rest : kTreeBits;
	std::uint64_t value = 1;
	value = (value << top) | tree_decode(d, n->tree[length], top);
	for (int i = rest - top - 1; i >= 0; --i) {
		value = (value << 1) | static_cast<std::uint64_t>(d->bit(&n->low[length][i]));
	}
	*v = value;
	return true;
}

std::uint64_t zigzag(std::int64_t d) {
	return (static_cast<std::uint64_t>(d) << 1) ^ static_cast<std::uint64_t>(d >> 63);
}

std::int64_t unzigzag(std::uint64_t z) {
	return static_cast<std::int64_t>(z >> 1) ^ -static_cast<std::int64_t>(z & 1);
}

std::uint64_t bits_of(double t) {
	std::uint64_t b = 0;
	std::memcpy(&b, &t, sizeof b);
	return b;
}

// previous in steps of a grid (0 past a million seconds, coded raw).
std::int64_t base_of(double previous, double per) {
	return std::fabs(previous) < kLargestGridded ? static_cast<std::int64_t>(std::round(previous * per)) : 0;
}

void grids_of(double coarsest, double grids[kCodedGrids]) {
	double per = coarsest;
	for (int g = 0; g < kCodedGrids; ++g) {
		grids[g] = per;
		per *= kFiner;
	}
}

void code_half(Encoder *e, Model *m, int half, const std::vector<double> &times, double coarsest) {
	double grids[kCodedGrids];
	grids_of(coarsest, grids);
	double previous = 0.0;
	int kind_before = kStart;
	for (std::size_t i = 0; i < times.size(); ++i) {
		const double t = times[i];
		int kind = kRaw;
		std::int64_t delta = 0;
		if (i > 0 && t == previous && std::signbit(t) == std::signbit(previous)) {
			kind = kRepeat;
		} else if (std::fabs(t) < kLargestGridded && !(t == 0.0 && std::signbit(t))) {
			for (int g = 0; g < kCodedGrids; ++g) {
				if (std::round(t * grids[g]) / grids[g] == t) {
					kind = g;
					delta = static_cast<std::int64_t>(std::round(t * grids[g])) - base_of(previous, grids[g]);
					break;
				}
			}
		}
		tree_code(e, m->kind[half][kind_before], kKindBits, static_cast<std::uint32_t>(kind));
		if (kind < kCodedGrids) {
			code_number(e, &m->number[half][kind], zigzag(delta));
		} else if (kind == kRaw) {
			code_number(e, &m->number[half][kCodedGrids], zigzag(static_cast<std::int64_t>(bits_of(t) - bits_of(previous))));
		}
		previous = t;
		kind_before = kind;
	}
}

Status refused(const std::string &why) {
	return Status::fail(Code::invalid_data, "the coded timing " + why);
}

} // namespace

std::string code_times(const std::vector<double> &source, const std::vector<double> &playback, double coarsest) {
	Encoder e;
	std::unique_ptr<Model> m(new Model());
	code_half(&e, m.get(), 0, source, coarsest);
	code_half(&e, m.get(), 1, playback, coarsest);
	return e.finish();
}

std::string code_map(const TimeMap &map, double coarsest) {
	return code_times(map.source(), map.playback(), coarsest);
}

Status decode_map(const std::string &stream, std::size_t count, double coarsest, TimeMap *out) {
	if (count == 0 || count > kMostTuples || stream.size() < static_cast<std::size_t>(kFlushBytes) ||
	        count > kMostTuplesPerByte * stream.size()) {
		return refused("cannot hold " + std::to_string(count) + " tuples in " + std::to_string(stream.size()) + " bytes");
	}
	double grids[kCodedGrids];
	grids_of(coarsest, grids);
	Decoder d(stream);
	if (!d.good()) {
		return refused("does not start as a coded timing does");
	}
	std::unique_ptr<Model> m(new Model());
	std::vector<double> halves[2];
	for (int half = 0; half < 2; ++half) {
		std::vector<double> &times = halves[half];
		times.reserve(std::min(count, kFirstReserve));
		double previous = 0.0;
		int kind_before = kStart;
		for (std::size_t i = 0; i < count; ++i) {
			const int kind = static_cast<int>(tree_decode(&d, m->kind[half][kind_before], kKindBits));
			double t = previous;
			std::uint64_t z = 0;
			if (kind == kStart || (kind == kRepeat && i == 0)) {
				return refused("holds kind " + std::to_string(kind) + " at time " + std::to_string(i));
			}
			if (kind != kRepeat && !decode_number(&d, &m->number[half][kind == kRaw ? kCodedGrids : kind], &z)) {
				return refused("holds a number longer than 64 bits at time " + std::to_string(i));
			}
			if (kind == kRaw) {
				const std::uint64_t bits = bits_of(previous) + static_cast<std::uint64_t>(unzigzag(z));
				std::memcpy(&t, &bits, sizeof t);
			} else if (kind < kCodedGrids) {
				// Unsigned, so a damaged difference wraps rather than overflows.
				const std::uint64_t steps =
				        static_cast<std::uint64_t>(base_of(previous, grids[kind])) + static_cast<std::uint64_t>(unzigzag(z));
				t = static_cast<double>(static_cast<std::int64_t>(steps)) / grids[kind];
			}
			if (!d.good()) {
				return refused("ends early");
			}
			if (!std::isfinite(t)) {
				return refused("holds a time that is not finite");
			}
			// A finalized map's playback only goes forward: refused at once,
			// not after the whole stream.
			if (half == 1 && i > 0 && !(t > previous)) {
				return refused("holds a playback time not after the one before it at time " + std::to_string(i));
			}
			times.push_back(t);
			previous = t;
			kind_before = kind;
		}
	}
	if (!d.whole()) {
		return refused("has bytes after its last tuple");
	}
	TimeMap map;
	const Status s = map.assign_finalized(halves[0], halves[1]);
	if (!s.ok()) {
		return refused("is not a valid timing: " + s.message);
	}
	*out = std::move(map);
	return Status::success();
}

} // namespace dragimation
