#pragma once
// sparsedg bench: how a row is measured (wall and CPU time over repeats, the row's peak memory)
// and printed.
#include <functional>
#include <string>

namespace sdg::cli::bench {

struct Timing {
    double median = 0, min = 0, max = 0, cpu = 0, peakMb = 0;
    int repeats = 0;
};

struct RowInfo {
    std::string stage, data;
    long long n = 0;
    int frames = 0, k = 0, iterations = 0;
    std::string objective, notes;
};

double now();
// Peak resident memory since the last reset (VmHWM; reset by writing 5 to clear_refs, Linux >= 4.0).
bool resetPeak();
double peakMegabytes();
// Runs body(r) for r = 0..repeats-1; setup(r), if given, runs before each repeat, untimed.
Timing measure(int repeats, const std::function<void(int)>& body, const std::function<void(int)>& setup = {});
std::string seconds(double s);
void printHeader();
void printRow(const RowInfo& r, const Timing& t);
std::string format(const char* fmt, double a, double b = 0, double c = 0, double d = 0, double e = 0);

}  // namespace sdg::cli::bench
