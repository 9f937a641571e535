// What a user must be able to rely on: inputs are never modified, an interrupted run leaves the
// previous result intact, a request that cannot fit is refused before it allocates.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "sparsedg/io/frame_folder_importer.h"
#include "sparsedg/decompose/decomposition.h"
#include "sparsedg/pipeline/decompose.h"
#include "sparsedg/core/errors.h"
#include "sparsedg/io/make_sequence.h"
#include "../support.h"

using namespace sdg;
namespace fs = std::filesystem;

namespace {

void copyFrames(const std::string& from, const std::string& to, int every) {
    fs::create_directories(to);
    int i = 0;
    for (const std::string& file : listFrameFiles(from))
        if (i++ % every == 0) fs::copy_file(file, fs::path(to) / fs::path(file).filename());
}

std::string snapshot(const std::string& folder) {
    std::string all;
    for (const std::string& file : listFrameFiles(folder)) all += file + "\n" + test::readText(file);
    return all;
}

}  // namespace

TEST_CASE("the input frames are never modified", "[robustness]") {
    test::TempDir dir;
    copyFrames(test::sourcePath("resources/example"), dir.file("frames"), 4);
    const std::string before = snapshot(dir.file("frames"));
    std::string out;
    REQUIRE(test::runCli("decompose '" + dir.file("frames") + "' -o '" + dir.file("r.h5") + "' -K 3 --iterations 2", &out) == 0);
    REQUIRE(test::runCli("export '" + dir.file("r.h5") + "' -o '" + dir.file("anim") + "' --animation", &out) == 0);
    CHECK(snapshot(dir.file("frames")) == before);
}

TEST_CASE("Ctrl-C stops a decomposition, writes nothing and keeps the previous result", "[robustness][cli]") {
    test::TempDir dir;
    // Small enough that the steps between two progress reports stay short on a loaded machine.
    test::writeObjFrames(test::articulatedTube(19, 32, 40), dir.file("frames"));  // 2,496 triangles
    const std::string result = dir.file("result.h5");
    test::writeText(result, "the previous result");
    const char* cli = test::cliPath();
    int pipeFds[2];
    REQUIRE(pipe(pipeFds) == 0);
    const pid_t child = fork();
    REQUIRE(child >= 0);
    if (child == 0) {
        // A long run: many components, many iterations, no tolerance; progress lines on the pipe.
        dup2(pipeFds[1], STDERR_FILENO);
        close(pipeFds[0]);
        close(pipeFds[1]);
        execl(cli, "sparsedg", "decompose", dir.file("frames").c_str(), "-o", result.c_str(), "-K", "200",
              "--iterations", "1000", "--tolerance", "0", static_cast<char*>(nullptr));
        _exit(127);
    }
    close(pipeFds[1]);
    // Interrupt once it reports progress (its handler is installed and the work has begun), not
    // after a fixed sleep, which a loaded machine can outlast before the program has started.
    std::string output;
    char buffer[4096];
    ssize_t n = 0;
    while (output.find('\n') == std::string::npos && (n = read(pipeFds[0], buffer, sizeof buffer)) > 0)
        output.append(buffer, static_cast<size_t>(n));
    INFO("first progress: " << output);
    kill(child, SIGINT);
    const auto start = std::chrono::steady_clock::now();
    while ((n = read(pipeFds[0], buffer, sizeof buffer)) > 0) output.append(buffer, static_cast<size_t>(n));
    close(pipeFds[0]);
    int status = 0;
    waitpid(child, &status, 0);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    INFO("output: " << output);
    // Exit status 130 is the interrupt's (a run to the end exits 0 and writes the result); the
    // latency is printed, not asserted: a loaded machine decides it.
    WARN("stopped " << seconds << " s after the interrupt");
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    CHECK(output.find("interrupted; nothing was written") != std::string::npos);
    CHECK(test::readText(result) == "the previous result");
    for (const auto& entry : fs::directory_iterator(dir.path()))
        CHECK(entry.path().filename().string().find("tmp") == std::string::npos);
}

TEST_CASE("a decomposition that would not fit in memory is refused with its estimate", "[robustness]") {
    const TriangleMesh g = test::grid(1, 1, 300, 300);  // 180,000 triangles
    Positions moved = g.vertices;
    moved.col(2).array() += 0.01 * moved.col(0).array().square();
    const MeshSequence seq = makeSequence(g.faces, {g.vertices, moved}, {"a", "b"});
    DecompositionSettings s;
    s.solver.components = 100000;
    try {
        decompose(seq, s);
        FAIL("no error");
    } catch (const ParameterError& e) {
        CHECK_THAT(e.what(), Catch::Contains("GB of memory"));
    }
}

TEST_CASE("a single frame is refused with a clear message", "[robustness]") {
    const TriangleMesh g = test::grid(1, 1, 4, 4);
    const MeshSequence seq = makeSequence(g.faces, {g.vertices}, {"only.obj"});
    CHECK_THROWS_WITH(decompose(seq, DecompositionSettings{}), Catch::Contains("at least 2"));
}
