# SPDX-License-Identifier: MIT
# gran::study: analysis of runs: the paper's figures, their criteria (physics.md §5) and report; parameter
# sweeps into an SQLite results database (docs/SWEEPS.md) and the per-run classification (docs/REGIMES.md).
# The PNGs are rendered by librsvg with cairo, linked as libraries (Debian librsvg2-dev, libcairo2-dev).
find_package(PkgConfig REQUIRED)
pkg_check_modules(GRAN_RSVG REQUIRED IMPORTED_TARGET librsvg-2.0 cairo)

set(GRAN_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(gran_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${GRAN_GENERATED_DIR}/gran_git_commit.hpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/git_commit.cmake
  BYPRODUCTS ${GRAN_GENERATED_DIR}/gran_git_commit.hpp
  COMMENT "git commit for the sweep database")

add_library(gran_study STATIC
  src/bagnold.cpp
  src/classify.cpp
  src/compare.cpp
  src/criteria.cpp
  src/criteria_tools.cpp
  src/evaluate.cpp
  src/figure_files.cpp
  src/figures.cpp
  src/plot_svg.cpp
  src/recorder.cpp
  src/report.cpp
  src/reproduce.cpp
  src/svg_png.cpp
  src/sweep_db.cpp
  src/sweep_results.cpp
  src/sweep_run.cpp
  src/sweep_spec.cpp)
add_library(gran::study ALIAS gran_study)
add_dependencies(gran_study gran_git_commit)
target_include_directories(gran_study PUBLIC include PRIVATE src ${GRAN_GENERATED_DIR})
target_link_libraries(gran_study PUBLIC gran::io
                      PRIVATE Eigen3::Eigen nlohmann_json::nlohmann_json SQLite::SQLite3 PkgConfig::GRAN_RSVG
                              gran_engine_flags gran_warnings)
set_target_properties(gran_study PROPERTIES POSITION_INDEPENDENT_CODE ON)
