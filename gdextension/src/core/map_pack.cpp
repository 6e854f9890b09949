#include "map_pack.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

namespace dragimation {

namespace {

// Each grid is this many times finer than the one before.
constexpr double kFiner = 100.0;
constexpr std::uint64_t kRaw = 3;
constexpr std::uint64_t kRepeat = 7;
constexpr int kMostVarintBytes = 9;
constexpr double kLargestGridded = 1e6;
const char kLetters[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// previous in steps of a grid (0 past a million seconds, packed raw).
std::int64_t base_of(double previous, double per) {
	return std::fabs(previous) < kLargestGridded ? static_cast<std::int64_t>(std::round(previous * per)) : 0;
}

void append_varint(std::string *out, std::uint64_t value) {
	while (value >= 128) {
		out->push_back(static_cast<char>((value & 127) | 128));
		value >>= 7;
	}
	out->push_back(static_cast<char>(value));
}

bool read_varint(const std::string &in, std::size_t *at, std::uint64_t *value) {
	*value = 0;
	for (int k = 0; k < kMostVarintBytes; ++k) {
		if (*at >= in.size()) {
			return false;
		}
		const std::uint64_t b = static_cast<unsigned char>(in[(*at)++]);
		*value |= (b & 127) << (7 * k);
		if (b < 128) {
			return true;
		}
	}
	return false;
}

void pack_times(const std::vector<double> &times, double coarsest, std::string *out) {
	const double grids[3] = {coarsest, coarsest * kFiner, coarsest * kFiner * kFiner};
	double previous = 0.0;
	for (std::size_t i = 0; i < times.size(); ++i) {
		const double t = times[i];
		if (i > 0 && t == previous && std::signbit(t) == std::signbit(previous)) {
			out->push_back(static_cast<char>(kRepeat));
			continue;
		}
		bool packed = false;
		for (std::uint64_t grid = 0; grid < 3 && !packed; ++grid) {
			const double per = grids[grid];
			if (std::fabs(t) < kLargestGridded && std::round(t * per) / per == t && !(t == 0.0 && std::signbit(t))) {
				const std::int64_t delta = static_cast<std::int64_t>(std::round(t * per)) - base_of(previous, per);
				const std::uint64_t zigzag = (static_cast<std::uint64_t>(delta) << 1) ^ static_cast<std::uint64_t>(delta >> 63);
				append_varint(out, (zigzag << 2) | grid);
				packed = true;
			}
		}
		if (!packed) {
			out->push_back(static_cast<char>(kRaw));
			std::uint64_t bits = 0;
			std::memcpy(&bits, &t, sizeof bits);
			for (int b = 0; b < 8; ++b) {
				out->push_back(static_cast<char>((bits >> (8 * b)) & 255));
			}
		}
		previous = t;
	}
}

Status refused(const std::string &why) {
	return Status::fail(Code::invalid_data, "the packed timing " + why);
}

} // namespace

std::string pack_map(const TimeMap &map, double coarsest) {
	std::string out;
	pack_times(map.source(), coarsest, &out);
	pack_times(map.playback(), coarsest, &out);
	return out;
}

Status unpack_map(const std::string &stream, std::size_t count, double coarsest, TimeMap *out) {
	const double grids[3] = {coarsest, coarsest * kFiner, coarsest * kFiner * kFiner};
	if (count == 0 || count > stream.size() / 2) {
		return refused("cannot hold " + std::to_string(count) + " tuples in " + std::to_string(stream.size()) + " bytes");
	}
	std::vector<double> halves[2];
	std::size_t at = 0;
	for (std::vector<double> &times : halves) {
		times.reserve(count);
		double previous = 0.0;
		for (std::size_t i = 0; i < count; ++i) {
			std::uint64_t u = 0;
			if (!read_varint(stream, &at, &u)) {
				return refused("ends or breaks at byte " + std::to_string(at));
			}
			double t = 0.0;
			if (u == kRaw) {
				if (at + 8 > stream.size()) {
					return refused("ends at byte " + std::to_string(at));
				}
				std::uint64_t bits = 0;
				for (int b = 0; b < 8; ++b) {
					bits |= static_cast<std::uint64_t>(static_cast<unsigned char>(stream[at + b])) << (8 * b);
				}
				at += 8;
				std::memcpy(&t, &bits, sizeof t);
			} else if (u == kRepeat && i > 0) {
				t = previous;
			} else if ((u & 3) == kRaw) {
				return refused("holds code " + std::to_string(u) + " at byte " + std::to_string(at));
			} else {
				const double per = grids[u & 3];
				const std::uint64_t zigzag = u >> 2;
				const std::int64_t delta = static_cast<std::int64_t>(zigzag >> 1) ^ -static_cast<std::int64_t>(zigzag & 1);
				t = static_cast<double>(base_of(previous, per) + delta) / per;
			}
			if (!std::isfinite(t)) {
				return refused("holds a time that is not finite");
			}
			times.push_back(t);
			previous = t;
		}
	}
	if (at != stream.size()) {
		return refused("has " + std::to_string(stream.size() - at) + " bytes after its last tuple");
	}
	TimeMap map;
	const Status s = map.assign_finalized(halves[0], halves[1]);
	if (!s.ok()) {
		return refused("is not a valid timing: " + s.message);
	}
	*out = std::move(map);
	return Status::success();
}

std::string to_base64(const std::string &bytes) {
	std::string out;
	out.reserve((bytes.size() + 2) / 3 * 4);
	for (std::size_t i = 0; i < bytes.size(); i += 3) {
		const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
		std::uint32_t v = 0;
		for (std::size_t k = 0; k < 3; ++k) {
			v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
		}
		for (std::size_t k = 0; k < 4; ++k) {
			out.push_back(k <= n ? kLetters[(v >> (18 - 6 * k)) & 63] : '=');
		}
	}
	return out;
}

bool from_base64(const std::string &text, std::string *bytes) {
	if (text.size() % 4 != 0) {
		return false;
	}
	int value_of[256];
	for (int &v : value_of) {
		v = -1;
	}
	for (int k = 0; k < 64; ++k) {
		value_of[static_cast<unsigned char>(kLetters[k])] = k;
	}
	std::string out;
	out.reserve(text.size() / 4 * 3);
	for (std::size_t i = 0; i < text.size(); i += 4) {
		const bool last = i + 4 == text.size();
		std::size_t pad = 0;
		std::uint32_t v = 0;
		for (std::size_t k = 0; k < 4; ++k) {
			const char c = text[i + k];
			if (c == '=' && last && k >= 2) {
				++pad;
				v <<= 6;
				continue;
			}
			const int d = value_of[static_cast<unsigned char>(c)];
			if (d < 0 || pad > 0) {
				return false;
			}
			v = (v << 6) | static_cast<std::uint32_t>(d);
		}
		if ((pad == 2 && (v & 0xFFFF) != 0) || (pad == 1 && (v & 0xFF) != 0)) {
			return false;
		}
		for (std::size_t k = 0; k < 3 - pad; ++k) {
			out.push_back(static_cast<char>((v >> (16 - 8 * k)) & 255));
		}
	}
	*bytes = std::move(out);
	return true;
}

} // namespace dragimation
