#include "bench/bench_measurement.h"

#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <vector>

namespace sdg::cli::bench {

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double cpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

bool resetPeak() {
    std::ofstream out("/proc/self/clear_refs");
    out << "5";
    out.flush();
    return static_cast<bool>(out);
}

double peakMegabytes() {
    std::ifstream in("/proc/self/status");
    std::string line;
    while (std::getline(in, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;  // kB
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss) / 1024.0;
}


Timing measure(int repeats, const std::function<void(int)>& body, const std::function<void(int)>& setup) {
    std::vector<double> wall, cpu;
    double peak = 0;
    for (int r = 0; r < repeats; ++r) {
        if (setup) setup(r);
        resetPeak();
        const double c0 = cpuSeconds(), t0 = now();
        body(r);
        wall.push_back(now() - t0);
        cpu.push_back(cpuSeconds() - c0);
        peak = std::max(peak, peakMegabytes());
    }
    Timing t;
    t.repeats = repeats;
    std::vector<double> sorted = wall;
    std::sort(sorted.begin(), sorted.end());
    t.median = sorted[sorted.size() / 2];
    t.min = sorted.front();
    t.max = sorted.back();
    std::sort(cpu.begin(), cpu.end());
    t.cpu = cpu[cpu.size() / 2];
    t.peakMb = peak;
    return t;
}

std::string seconds(double s) {
    char buf[32];
    if (s < 1e-3)
        std::snprintf(buf, sizeof buf, "%.1f us", s * 1e6);
    else if (s < 1)
        std::snprintf(buf, sizeof buf, "%.2f ms", s * 1e3);
    else
        std::snprintf(buf, sizeof buf, "%.2f s", s);
    return buf;
}


void printHeader() {
    std::printf("%-26s %-22s %7s %4s %4s %4s %3s %11s %-23s %10s %8s %14s  %s\n", "stage", "data", "N", "F", "K", "it", "thr",
                "wall", "(min-max)", "cpu", "peak MB", "objective", "notes");
    std::fflush(stdout);
}

void printRow(const RowInfo& r, const Timing& t) {
    const std::string spread = "(" + seconds(t.min) + " - " + seconds(t.max) + ")";
    std::printf("%-26s %-22s %7lld %4d %4d %4s %3d %11s %-23s %10s %8.0f %14s  %s\n", r.stage.c_str(), r.data.c_str(), r.n,
                r.frames, r.k, r.iterations > 0 ? std::to_string(r.iterations).c_str() : "-", omp_get_max_threads(),
                seconds(t.median).c_str(), spread.c_str(), seconds(t.cpu).c_str(), t.peakMb,
                r.objective.empty() ? "-" : r.objective.c_str(), r.notes.c_str());
    std::fflush(stdout);
}

std::string format(const char* fmt, double a, double b, double c, double d, double e) {
    char buf[256];
    std::snprintf(buf, sizeof buf, fmt, a, b, c, d, e);
    return buf;
}

}  // namespace sdg::cli::bench
