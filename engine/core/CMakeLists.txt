# SPDX-License-Identifier: MIT
# gran::core: the physics. Public headers in include/gran/core/, internals in src/.
add_library(gran_core STATIC
  src/bed.cpp
  src/cell_grid.cpp
  src/clusters.cpp
  src/forces.cpp
  src/frame.cpp
  src/inspect.cpp
  src/integrator.cpp
  src/isa.cpp
  src/memory.cpp
  src/neighbours.cpp
  src/observe.cpp
  src/params.cpp
  src/profiles.cpp
  src/reorder.cpp
  src/restitution.cpp
  src/scenario.cpp
  src/serialize.cpp
  src/simulation.cpp
  src/step.cpp
  src/stability.cpp
  src/state_checks.cpp
  src/thread_pool.cpp
  src/wrap.cpp)
add_library(gran::core ALIAS gran_core)
target_include_directories(gran_core PUBLIC include PRIVATE src)
target_link_libraries(gran_core PUBLIC Threads::Threads
                      PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json gran_engine_flags gran_warnings)
target_compile_features(gran_core PUBLIC cxx_std_20)
target_compile_definitions(gran_core PUBLIC GRAN_VERSION="${PROJECT_VERSION}")
set_target_properties(gran_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
