#pragma once
// The GUI thread's share of the cores. The core's per-triangle loops use OpenMP; on the GUI
// thread (a pose after each slider move) a team of threads would spin-wait between loops,
// competing with the decomposition workers and Mesa's render threads on a 2-core machine (a pose
// took 11-12 ms instead of 1.6-2.9 ms beside a running decomposition on ict-facehead, K = 100).
// Workers of the thread pool keep all cores (or the Threads setting).
namespace studio {

// Call on the GUI thread before any core work: its OpenMP loops then run on that thread alone.
void configureGuiThreadCompute();

}  // namespace studio
