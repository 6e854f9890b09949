// A finalized time map coded exactly and compactly, and back: the stream
// format 5 of the kept timing stores (in base64) for each of its timings.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "status.h"
#include "time_map.h"

namespace dragimation {

// The grids of a coded timing: coarsest steps a second, then each ten times
// finer.
constexpr int kCodedGrids = 5;

// The stream of source then playback (equally long; any times, so a test can
// code what no finalized map holds), arithmetic coded with adaptive binary
// probabilities: per time, its kind (a grid, the time before repeated, or
// raw) in the context of the kind before it; on a grid, the zigzag
// difference in its steps from the time before rounded to it; raw, the
// zigzag difference of its IEEE-754 bits from the bits of the time before.
// Every time reads back bit for bit.
std::string code_times(const std::vector<double> &source, const std::vector<double> &playback, double coarsest);

// code_times of map's tuples.
std::string code_map(const TimeMap &map, double coarsest);

// out = the finalized map of count tuples that stream (coded with the grids
// of coarsest) holds; refused (invalid_data, out unchanged) when the stream
// is too short for count, does not start as a coded stream does, ends early,
// has bytes left over, holds a kind or a length that is none, a time that is
// not finite, or times that do not make a finalized map.
Status decode_map(const std::string &stream, std::size_t count, double coarsest, TimeMap *out);

} // namespace dragimation
