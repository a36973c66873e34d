// Compiled as if it were a file of the module it is built for (tests/CMakeLists.txt): the include resolves
// only where that module depends on the schedule module.
#include <mend/schedule/planner.hpp>

namespace mend::layer_probe {
[[maybe_unused]] constexpr auto plan_entry = &schedule::plan;
}
