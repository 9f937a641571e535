// The error hierarchy: failures the user can act on are Errors; a cancel is not one, so code that
// handles failures (skips an unreadable file, shows a message) can never swallow it.
#include "../support.h"
#include "sparsedg/core/progress.h"

using namespace sdg;

namespace {

// What a caller that tolerates failures does: count them and carry on.
template <typename F>
void tolerateFailures(F&& work, int& failures) {
    try {
        work();
    } catch (const Error&) {
        ++failures;
    } catch (const std::exception&) {
        ++failures;
    }
}

}  // namespace

TEST_CASE("a cancel passes through handlers of Error and std::exception", "[errors]") {
    int failures = 0;
    const ProgressCallback stop = [](const ProgressInfo&) { return false; };
    REQUIRE_THROWS_AS(tolerateFailures([&] { reportProgress(stop, {"loading", 1, 2, 0.0, {}}); }, failures), Cancelled);
    CHECK(failures == 0);
}

TEST_CASE("input and parameter errors are Errors, with their messages", "[errors]") {
    int failures = 0;
    tolerateFailures([] { throw InputError("frames/a.obj", 12, "bad vertex"); }, failures);
    tolerateFailures([] { throw ParameterError("--dmin must be >= 0"); }, failures);
    CHECK(failures == 2);
    CHECK(std::string(InputError("frames/a.obj", 12, "bad vertex").what()) == "frames/a.obj:12: bad vertex");
    CHECK(std::string(InputError("frames/a.obj", 0, "empty file").what()) == "frames/a.obj: empty file");
    const ProgressCallback go = [](const ProgressInfo&) { return true; };
    CHECK_NOTHROW(reportProgress(go, {"loading", 1, 2, 0.0, {}}));
}
