#pragma once
// Sums over a range that give the same bits for any thread count and run after run (issue 30,
// item 5). An OpenMP reduction, or per-thread partials added in completion order, sums in an
// order that depends on the thread count and on timing; here the range is cut into blocks whose
// boundaries depend on the range's length only, one thread forms each block's partial in index
// order, and the partials are added in block order.
#include <algorithm>
#include <cstdint>
#include <exception>
#include <vector>

namespace sdg {

// Blocks of at least `minBlock` indices, at most `maxBlocks` of them: a function of n only.
inline int orderedBlockCount(std::int64_t n, std::int64_t minBlock, int maxBlocks) {
    if (n <= 0) return 1;
    const std::int64_t blocks = (n + minBlock - 1) / std::max<std::int64_t>(1, minBlock);
    return static_cast<int>(std::clamp<std::int64_t>(blocks, 1, std::max(1, maxBlocks)));
}

// [begin, end) of block `block` of `blocks` over n indices.
inline std::int64_t orderedBlockBegin(std::int64_t n, int blocks, int block) {
    return n * block / blocks;
}

// partial(b) = zero(), then body(begin, end, partial(b)) for each block (in parallel); returns
// partial(0) + partial(1) + ... in that order. T needs operator+=. The first exception a block
// throws is rethrown after the loop.
template <class T, class Zero, class Body>
T orderedSum(std::int64_t n, int blocks, Zero&& zero, Body&& body) {
    std::vector<T> partial(static_cast<size_t>(blocks));
    std::exception_ptr error;
#pragma omp parallel for schedule(dynamic, 1) if (blocks > 1)
    for (int b = 0; b < blocks; ++b) {
        try {
            partial[static_cast<size_t>(b)] = zero();
            body(orderedBlockBegin(n, blocks, b), orderedBlockBegin(n, blocks, b + 1), partial[static_cast<size_t>(b)]);
        } catch (...) {
#pragma omp critical(sdg_ordered_sum_error)
            if (!error) error = std::current_exception();
        }
    }
    if (error) std::rethrow_exception(error);
    T total = std::move(partial[0]);
    for (int b = 1; b < blocks; ++b) total += partial[static_cast<size_t>(b)];
    return total;
}

}  // namespace sdg
