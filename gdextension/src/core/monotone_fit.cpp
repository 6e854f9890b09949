#include "monotone_fit.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace dragimation {

namespace {

struct Block {
	double mean = 0.0;
	std::size_t count = 0;
	double centre = 0.0; // mean of the block's times
};

// The value at time t on the line through the centres of blocks a and b (a's
// or b's own mean where the other is past an end, or the centres coincide).
double between(double t, const std::vector<Block> &blocks, std::ptrdiff_t a, std::ptrdiff_t b) {
	const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(blocks.size());
	if (a < 0) {
		return blocks[b].mean;
	}
	if (b >= n) {
		return blocks[a].mean;
	}
	const double span = blocks[b].centre - blocks[a].centre;
	if (!(span > 0.0)) {
		return blocks[a].mean;
	}
	const double u = std::clamp((t - blocks[a].centre) / span, 0.0, 1.0);
	return blocks[a].mean + (blocks[b].mean - blocks[a].mean) * u;
}

} // namespace

Status fit_non_decreasing(const std::vector<double> &values, const std::vector<double> &at, std::vector<double> *out) {
	out->clear();
	if (values.size() != at.size()) {
		return Status::fail(Code::invalid_argument, "the values and their times differ in number");
	}
	for (std::size_t i = 0; i < values.size(); ++i) {
		if (!std::isfinite(values[i]) || !std::isfinite(at[i])) {
			return Status::fail(Code::not_finite, "a value or a time to fit is not a finite number");
		}
	}
	std::vector<Block> blocks;
	for (double v : values) {
		blocks.push_back({v, 1, 0.0});
		while (blocks.size() > 1 && blocks[blocks.size() - 2].mean > blocks.back().mean) {
			const Block last = blocks.back();
			blocks.pop_back();
			Block &merged = blocks.back();
			const std::size_t count = merged.count + last.count;
			merged.mean = (merged.mean * static_cast<double>(merged.count) + last.mean * static_cast<double>(last.count)) /
			              static_cast<double>(count);
			merged.count = count;
		}
	}
	std::size_t first = 0;
	for (Block &b : blocks) {
		double total = 0.0;
		for (std::size_t i = first; i < first + b.count; ++i) {
			total += at[i];
		}
		b.centre = total / static_cast<double>(b.count);
		first += b.count;
	}
	out->reserve(values.size());
	first = 0;
	for (std::size_t k = 0; k < blocks.size(); ++k) {
		const std::ptrdiff_t b = static_cast<std::ptrdiff_t>(k);
		for (std::size_t i = first; i < first + blocks[k].count; ++i) {
			if (blocks[k].count == 1) {
				out->push_back(blocks[k].mean);
			} else if (at[i] < blocks[k].centre) {
				out->push_back(between(at[i], blocks, b - 1, b));
			} else {
				out->push_back(between(at[i], blocks, b, b + 1));
			}
		}
		first += blocks[k].count;
	}
	return Status::success();
}

} // namespace dragimation
