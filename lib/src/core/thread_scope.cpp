#include "sparsedg/core/thread_scope.h"

#include <omp.h>

namespace sdg {

ThreadScope::ThreadScope(int threads) : previous_(omp_get_max_threads()) {
    if (threads > 0) omp_set_num_threads(threads);
}

ThreadScope::~ThreadScope() { omp_set_num_threads(previous_); }

}  // namespace sdg
