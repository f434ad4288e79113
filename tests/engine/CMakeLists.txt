# SPDX-License-Identifier: MIT
set(ENGINE_TEST_SOURCES
  angle_test.cpp
  bagnold_test.cpp
  bad_input_test.cpp
  bed_test.cpp
  checkpoint_test.cpp
  classify_test.cpp
  clusters_test.cpp
  collision_test.cpp
  criteria_pass_fail_test.cpp
  energy_momentum_test.cpp
  forces_test.cpp
  frame_mailbox_test.cpp
  free_fall_test.cpp
  gear_position_order_test.cpp
  golden_hash_test.cpp
  hostile_input_test.cpp
  inspect_test.cpp
  interaction_test.cpp
  integrator_test.cpp
  isa_test.cpp
  neighbours_test.cpp
  observe_test.cpp
  output_integrity_test.cpp
  profiles_test.cpp
  provenance_test.cpp
  recorder_test.cpp
  reproduction_test.cpp
  restitution_test.cpp
  rolling_incline_test.cpp
  scenario_v2_test.cpp
  static_incline_test.cpp
  step_profile_test.cpp
  sweep_run_test.cpp
  sweep_spec_test.cpp
  threads_test.cpp
  wall_test.cpp)
# The list is the build's; this check only makes sure no test file in the folder is left out of it (a new
# *_test.cpp that is not listed would otherwise never run).
file(GLOB present RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(REMOVE_ITEM present ${ENGINE_TEST_SOURCES})
if(present)
  message(FATAL_ERROR "tests/engine: add ${present} to ENGINE_TEST_SOURCES in tests/engine/CMakeLists.txt")
endif()
add_executable(engine_tests ${ENGINE_TEST_SOURCES})
# Internals are reachable on purpose (Box2D's test pattern): contact law, bed, grid, integrator kernels.
target_include_directories(engine_tests PRIVATE ${PROJECT_SOURCE_DIR}/engine/core/src)
target_link_libraries(engine_tests PRIVATE gran::study GTest::gtest_main nlohmann_json::nlohmann_json SQLite::SQLite3)
target_compile_definitions(engine_tests PRIVATE CHUTE_CLI="$<TARGET_FILE:chute_cli>"
                                                GRAN_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(engine_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
add_dependencies(engine_tests chute_cli)  # the CLI tests run the real binary (CHUTE_CLI)
