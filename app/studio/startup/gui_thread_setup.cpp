#include "startup/gui_thread_setup.h"

#include <omp.h>

namespace studio {

// omp_set_num_threads sets the calling thread's ICV only: pool threads are not affected.
void configureGuiThreadCompute() { omp_set_num_threads(1); }

}  // namespace studio
