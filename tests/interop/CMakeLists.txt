# SPDX-License-Identifier: MIT
# Interoperability: exports read back by independent readers, and cross-validation against LAMMPS (Debian's
# lammps package, installed by scripts/install-deps.sh). These tests fail, never skip, when lmp is missing.
add_executable(interop_tests trajectory_readback_test.cpp lammps_crosscheck_test.cpp lammps_walls_bodies_test.cpp)
target_include_directories(interop_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/core/src)
target_link_libraries(interop_tests PRIVATE gran::study GTest::gtest_main)
gtest_discover_tests(interop_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
add_test(NAME lammps_deck_runs_on_1_and_2_ranks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deck_ranks_test.sh $<TARGET_FILE:chute_cli>)
