// Refusing a decomposition that would not fit in memory (core/memory_estimate.h).
#include <catch2/catch.hpp>

#include <cstdint>
#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/memory_estimate.h"

using namespace sdg;

TEST_CASE("the estimate holds at least the data and the components, and grows with every size", "[memory]") {
    const int F = 200, N = 20000, b = 9, K = 50, V = 10000;
    const std::uint64_t bytes = estimateDecompositionBytes(F, N, b, K, V);
    // X (F x bN doubles) and C (K x bN doubles) are both held at the peak.
    CHECK(bytes >= 8ull * (static_cast<std::uint64_t>(F) + K) * b * N);
    CHECK(estimateDecompositionBytes(2 * F, N, b, K, V) > bytes);
    CHECK(estimateDecompositionBytes(F, 2 * N, b, K, V) > bytes);
    CHECK(estimateDecompositionBytes(F, N, 3, K, V) < bytes);
    CHECK(estimateDecompositionBytes(F, N, b, 2 * K, V) > bytes);
    CHECK(estimateDecompositionBytes(F, N, b, K, 2 * V) > bytes);
}

TEST_CASE("sizes whose products exceed 32 bits do not overflow", "[memory]") {
    // 100,000 frames of a million triangles: 7.2e12 bytes for X alone.
    const std::uint64_t bytes = estimateDecompositionBytes(100000, 1000000, 9, 100, 500000);
    CHECK(static_cast<double>(bytes) >= 8.0 * 100000 * 9 * 1e6);
}

TEST_CASE("checkMemory refuses more than the machine can spare, with the estimate in the message", "[memory]") {
    const std::uint64_t available = availableMemoryBytes();
    REQUIRE(available > 0);  // Linux always reports its physical memory
    CHECK_NOTHROW(checkMemory(0));
    CHECK_NOTHROW(checkMemory(available / 2));
    try {
        checkMemory(available);  // above the 80% it may use
        FAIL("no ParameterError");
    } catch (const ParameterError& e) {
        CHECK_THAT(std::string(e.what()), Catch::Contains("GB of memory") && Catch::Contains("fewer components (K) or frames"));
    }
    CHECK_THROWS_AS(checkMemory(estimateDecompositionBytes(100000, 1000000, 9, 100, 500000)), ParameterError);
}
