# SPDX-License-Identifier: MIT
# gran_ui: every widget of the desktop app, as a static library so tests can drive MainWindow in-process.
# Its include root is this folder (consumers write #include "main_window.hpp"); the repository root is on
# nobody's include path. docs/ARCHITECTURE.md, "ui/", groups these files by concept.
add_library(gran_ui STATIC
  # the simulation thread and what it publishes
  sim_commands.hpp sim_controller.hpp sim_controller.cpp sim_worker.hpp sim_worker.cpp frame_pacing.hpp
  energy_series.hpp energy_series.cpp profile_window.hpp profile_window.cpp
  # the view
  viewport_widget.hpp viewport_widget.cpp disk_renderer.hpp disk_renderer.cpp frame_to_instances.hpp
  frame_to_instances.cpp level_of_detail.hpp level_of_detail.cpp scene_painter.hpp scene_painter.cpp
  view_transform.hpp view_transform.cpp colormap.hpp colormap.cpp theme.hpp theme.cpp
  # the main window and its parts
  main_window.hpp main_window.cpp main_window_menus.cpp action_table.hpp action_table.cpp
  input_policy.hpp input_policy.cpp banner.hpp banner.cpp status_readout.hpp status_readout.cpp
  recent_files.hpp recent_files.cpp step_profile_panel.hpp step_profile_panel.cpp control_panel.hpp control_panel.cpp charts_panel.hpp charts_panel.cpp
  chart_ticks.hpp text_dialog.hpp user_guide.hpp user_guide.cpp app_options.hpp app_options.cpp
  # exports and the scripted modes
  exporter.hpp exporter.cpp snapshot_export.hpp snapshot_export.cpp scripted_screenshot.hpp
  scripted_screenshot.cpp benchmark.hpp benchmark.cpp
  # the Reproduce menu
  reproduce_controller.hpp reproduce_controller.cpp reproduce_menu.hpp reproduce_menu.cpp figure_runner.hpp
  figure_runner.cpp figure_panel.hpp figure_panel.cpp figure_view.hpp
  # the classroom features (docs/GUI.md: Timeline, Recording a video, Inspecting a disk, Lessons, Scales)
  timeline.hpp timeline.cpp timeline_spill.hpp timeline_spill.cpp frame_file.hpp frame_file.cpp timeline_bar.hpp timeline_bar.cpp video_encoder.hpp video_encoder.cpp
  video_recorder.hpp video_recorder.cpp disk_inspector.hpp disk_inspector.cpp lessons.hpp lessons.cpp glossary.hpp glossary.cpp
  main_window_classroom.cpp
  # the Explore menu: the regime map of a sweep database (docs/SWEEPS.md)
  main_window_explore.cpp regime_map_panel.hpp regime_map_panel.cpp
  ${PROJECT_SOURCE_DIR}/resources/chute.qrc)
# Video recording (video_encoder.cpp) through FFmpeg's libraries (Debian: libavcodec-dev libavformat-dev
# libswscale-dev libavutil-dev; scripts/install-deps.sh).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
set_target_properties(gran_ui PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(gran_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gran_ui
  PUBLIC gran::study Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts Qt6::Svg
  PRIVATE gran_warnings PkgConfig::FFMPEG)
