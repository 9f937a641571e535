#pragma once
// Refusing work that would not fit in memory, before allocating it.
#include <cstdint>

namespace sdg {

// Bytes the decomposition needs at its peak (data, residual, ADMM state, geodesic cache).
std::uint64_t estimateDecompositionBytes(int frames, int elements, int blockSize, int components, int vertices);
// Physical memory of the machine (0 if unknown).
std::uint64_t availableMemoryBytes();
// Throws ParameterError with the estimate when it exceeds the available memory.
void checkMemory(std::uint64_t bytes);

}  // namespace sdg
