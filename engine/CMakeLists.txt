# SPDX-License-Identifier: MIT
# The engine is pure C++ (standard library, Eigen, nlohmann-json): it must never find or link Qt.
file(GLOB GRAN_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(gran_engine STATIC ${GRAN_ENGINE_SOURCES})
add_library(gran::engine ALIAS gran_engine)
target_include_directories(gran_engine PUBLIC include PRIVATE src)
target_link_libraries(gran_engine PUBLIC Eigen3::Eigen Threads::Threads PRIVATE nlohmann_json::nlohmann_json
                      gran_warnings)
target_compile_features(gran_engine PUBLIC cxx_std_20)
target_compile_definitions(gran_engine PUBLIC GRAN_VERSION="${PROJECT_VERSION}")
set_target_properties(gran_engine PROPERTIES POSITION_INDEPENDENT_CODE ON)
# sqrt without the errno branch: the engine never reads errno after math functions (no change to any value).
target_compile_options(gran_engine PRIVATE -fno-math-errno)
# Always, whatever GRAN_DETERMINISTIC_FP says for the rest of the build: the engine's AVX-512, AVX2 and
# baseline clones give the same bits only without fused multiply-adds (AVX-512 targets would fuse).
target_compile_options(gran_engine PRIVATE -ffp-contract=off)
# `#pragma omp simd` marks the loops that must vectorise (contact_slots.hpp); no OpenMP runtime is used.
target_compile_options(gran_engine PRIVATE -fopenmp-simd)
# The vector loops select between computed values; without this GCC sinks arithmetic into branches and then
# cannot if-convert them for AVX2 (no masked instructions). No computed value changes: the engine never
# reads floating-point exception flags.
target_compile_options(gran_engine PRIVATE -fno-trapping-math)
