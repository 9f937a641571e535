// Progress reporting and cancellation (core/progress.h).
#include <catch2/catch.hpp>

#include <string>

#include "sparsedg/core/errors.h"
#include "sparsedg/core/progress.h"

using namespace sdg;

TEST_CASE("reportProgress passes the report on, and a false answer cancels", "[progress]") {
    std::string stage;
    int step = 0, total = 0;
    bool poll = true;
    const ProgressCallback record = [&](const ProgressInfo& info) {
        stage = info.stage, step = info.step, total = info.total, poll = info.pollOnly;
        return true;
    };
    CHECK_NOTHROW(reportProgress(record, {"iteration", 3, 10, 1.5, "detail"}));
    CHECK(stage == "iteration");
    CHECK(step == 3);
    CHECK(total == 10);
    CHECK_FALSE(poll);

    int calls = 0;
    const ProgressCallback stop = [&](const ProgressInfo&) { return ++calls > 1; };  // cancels the first call only
    CHECK_THROWS_AS(reportProgress(stop, {"features", 1, 2, 0.0, {}}), Cancelled);
    CHECK_NOTHROW(reportProgress(stop, {"features", 2, 2, 0.0, {}}));
    CHECK(calls == 2);
}

TEST_CASE("without a callback nothing is reported and nothing cancels", "[progress]") {
    CHECK_NOTHROW(reportProgress({}, {"loading", 1, 1, 0.0, {}}));
    CHECK_NOTHROW(reportProgress(ProgressCallback(nullptr), {"loading", 1, 1, 0.0, {}}));
}
