// The thread count for a scope (core/thread_scope.h): set inside, restored after, 0 leaves it.
#include <catch2/catch.hpp>

#include <omp.h>

#include "sparsedg/core/thread_scope.h"

using namespace sdg;

TEST_CASE("a thread scope sets the OpenMP thread count and restores it when it ends", "[thread_scope]") {
    omp_set_num_threads(3);
    {
        ThreadScope one(1);
        CHECK(omp_get_max_threads() == 1);
        int team = 0;
#pragma omp parallel
        {
#pragma omp single
            team = omp_get_num_threads();
        }
        CHECK(team == 1);
        {
            ThreadScope two(2);  // nested: the inner one restores the outer one's count
            CHECK(omp_get_max_threads() == 2);
        }
        CHECK(omp_get_max_threads() == 1);
    }
    CHECK(omp_get_max_threads() == 3);
}

TEST_CASE("a thread scope of 0 threads leaves the count as it is", "[thread_scope]") {
    omp_set_num_threads(3);
    {
        ThreadScope all(0);
        CHECK(omp_get_max_threads() == 3);
        omp_set_num_threads(2);  // changed inside the scope: the scope still restores its start
    }
    CHECK(omp_get_max_threads() == 3);
}
