#include "cli/command.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace {

// A capacity metric allocates and frees the same few megabytes posture after posture (Qhull's
// facets, the LP workspaces). glibc returns the top of the heap to the system whenever 128 KiB are
// free there, so every call page-faults its memory back in: 10-13 % of an ICHM call (the
// reachable space, the human acceleration polytope). The command keeps up to 32 MiB instead.
void keep_freed_memory() {
#if defined(__GLIBC__)
  mallopt(M_TOP_PAD, 16 << 20);
  mallopt(M_TRIM_THRESHOLD, 32 << 20);
#endif
}

}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory();
  return capkit::cli::run_main(std::vector<std::string>(argv + 1, argv + argc));
}
