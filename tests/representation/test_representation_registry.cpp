// The registry (representation_registry.cpp): every method has its representation, and it is
// that method's, once per process.
#include <catch2/catch.hpp>

#include <set>

#include "sparsedg/representation/representation.h"

using namespace sdg;

TEST_CASE("the registry gives each method its own representation", "[representation]") {
    std::set<const Representation*> seen;
    for (Method m : {Method::DeformationGradient, Method::Vertex}) {
        const Representation& r = representationOf(m);
        CHECK(r.method() == m);
        CHECK(&representationOf(m) == &r);  // one object per method, not a new one per call
        seen.insert(&r);
    }
    CHECK(seen.size() == 2);
    // The two differ in what the rest of the library asks of them.
    CHECK(representationOf(Method::DeformationGradient).blockSize() == 9);
    CHECK(representationOf(Method::Vertex).blockSize() == 3);
}
