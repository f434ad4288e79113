# SPDX-License-Identifier: MIT
# Qt Test executables. Tests without GL run on the offscreen platform; the end-to-end test needs a real
# display (GL windows do not work on Qt 6.4's offscreen platform): CI runs ctest under xvfb-run.
function(gran_ui_test name)
  cmake_parse_arguments(T "NEEDS_GL" "" "" ${ARGN})
  add_executable(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE gran_ui Qt6::Test)
  add_test(NAME ${name} COMMAND ${name})
  if(T_NEEDS_GL)
    set_tests_properties(${name} PROPERTIES TIMEOUT 600)
  else()
    set_tests_properties(${name} PROPERTIES TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endif()
endfunction()

gran_ui_test(frame_to_instances_test)
gran_ui_test(level_of_detail_test)
gran_ui_test(sim_controller_test)
gran_ui_test(snapshot_export_test)
gran_ui_test(timeline_test)
gran_ui_test(video_test)
gran_ui_test(main_window_test NEEDS_GL)
gran_ui_test(reproduce_menu_test NEEDS_GL)
gran_ui_test(live_editing_test NEEDS_GL)
gran_ui_test(classroom_test NEEDS_GL)
gran_ui_test(regime_map_test NEEDS_GL)
gran_ui_test(export_faults_test NEEDS_GL)
gran_ui_test(form_test NEEDS_GL)
gran_ui_test(mouse_test NEEDS_GL)
gran_ui_test(walls_test NEEDS_GL)

# The real binary's scripted mode (needs a display, like main_window_test): run, save the window, exit 0.
add_test(NAME gui_screenshot_smoke
         COMMAND chute_gui --preset smoke --steps 500 --screenshot ${CMAKE_CURRENT_BINARY_DIR}/gui_screenshot_smoke.png)
set_tests_properties(gui_screenshot_smoke PROPERTIES TIMEOUT 300)
add_test(NAME gui_help COMMAND chute_gui --help)
set_tests_properties(gui_help PROPERTIES PASS_REGULAR_EXPRESSION "--screenshot")
add_test(NAME gui_bad_preset COMMAND chute_gui --preset no-such-preset)
set_tests_properties(gui_bad_preset PROPERTIES WILL_FAIL TRUE)
add_test(NAME gui_bad_figure COMMAND chute_gui --reproduce 2)  # Figs. 1 and 2 are sketches: refused, exit 2
set_tests_properties(gui_bad_figure PROPERTIES WILL_FAIL TRUE)
# A bad start-up file in scripted mode: exit 2 and no screenshot of the demo (issue 11, class 8).
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/gui_bad_scenario.json "{\"contact\": {\"mu\": -1}}")
add_test(NAME gui_bad_startup_file
         COMMAND ${CMAKE_COMMAND} -DGUI=$<TARGET_FILE:chute_gui> -DDIR=${CMAKE_CURRENT_BINARY_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/gui_bad_startup_file.cmake)
set_tests_properties(gui_bad_startup_file PROPERTIES TIMEOUT 120)

# Scripted recording end to end (needs a display and ffprobe): frame count, size, provenance, bad input.
add_test(NAME gui_record COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/gui_record_check.sh $<TARGET_FILE:chute_gui>
                                 ${CMAKE_CURRENT_BINARY_DIR}/gui_record)
set_tests_properties(gui_record PROPERTIES TIMEOUT 300)
