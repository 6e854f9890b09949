// A finalized time map packed exactly, and back: the stream the kept
// timing stores (deflated and in base64) for each of its timings.
#pragma once

#include <cstddef>
#include <string>

#include "status.h"
#include "time_map.h"

namespace dragimation {

// The stream of map (bytes in a string): its source times, then its
// playback times, each as a varint of (zigzag difference from the time
// before, in steps of its grid) * 4 + its grid (0, 1, 2: multiples of one
// step of coarsest, in steps a second, of a hundredth of that, of a ten
// thousandth), or 7 for the time before repeated, or 3 followed by the
// time's 8 bytes (little-endian IEEE-754). Every time reads back bit for bit.
std::string pack_map(const TimeMap &map, double coarsest);

// out = the finalized map of count tuples that stream (packed with the grids
// of coarsest) holds; refused (invalid_data, out unchanged) when the stream
// ends early, has bytes left over, holds a code that is none of those, a
// time that is not finite, or times that do not make a finalized map.
Status unpack_map(const std::string &stream, std::size_t count, double coarsest, TimeMap *out);

// Standard base64 (with padding) of bytes, and back: false when text is not
// that (wrong length, a letter outside the alphabet, bits after the end).
std::string to_base64(const std::string &bytes);
bool from_base64(const std::string &text, std::string *bytes);

} // namespace dragimation
