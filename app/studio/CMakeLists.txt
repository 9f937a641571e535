# SparseDG Studio: the desktop front end (core + Qt6 + VTK 9.1 without VTK's Qt module, see
# docs/qt6-vtk.md). The application's logic is a static library so that the GUI tests in
# tests/gui drive exactly the code the executable runs.
find_package(Qt6 6.2 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Charts)
# Components listed explicitly and none of VTK's Qt ones: without components VTK looks for Qt5.
find_package(VTK REQUIRED COMPONENTS
  CommonCore CommonDataModel RenderingCore RenderingOpenGL2 InteractionStyle
  RenderingFreeType RenderingAnnotation)

set(STUDIO_LIB_SOURCES
  docks/axis_ticks.cpp
  docks/component_dock.cpp
  docks/component_model.cpp
  docks/pose_library_dock.cpp
  docks/settings_dock.cpp
  docks/timeline_dock.cpp
  docks/wheel_guard.cpp
  document/document.cpp
  document/export_paths.cpp
  document/file_controller.cpp
  document/result_bundle.cpp
  editing/drag_tool.cpp
  editing/edit_history.cpp
  editing/marker_fit.cpp
  jobs/background_job.cpp
  jobs/decomposition_job.cpp
  jobs/job_progress_widget.cpp
  scripted/screenshot_runner.cpp
  scripted/slider_benchmark.cpp
  session/session_file.cpp
  session/session_keeper.cpp
  session/session_restore_prompt.cpp
  startup/example_locator.cpp
  startup/gui_thread_setup.cpp
  startup/opengl_setup.cpp
  startup/startup_options.cpp
  view/colour_tables.cpp
  view/frame_controls.cpp
  view/material_palette.cpp
  view/scene_controller.cpp
  view/sequence_slider.cpp
  view/textured_mesh.cpp
  view/view_annotations.cpp
  view/vtk_view_events.cpp
  view/vtk_view_widget.cpp
  window/about_text.cpp
  window/compare_window.cpp
  window/edit_actions.cpp
  window/evaluation_window.cpp
  window/file_actions.cpp
  window/help_menu.cpp
  window/main_window.cpp
  window/sequence_folder_dialog.cpp
  window/shortcut_table.cpp
  window/shortcut_router.cpp
  window/tooltip_wrapper.cpp
  window/unsaved_work_guard.cpp
  window/window_geometry.cpp
  window/window_status.cpp
)
add_library(sparsedg_studio_lib STATIC ${STUDIO_LIB_SOURCES})
set_target_properties(sparsedg_studio_lib PROPERTIES AUTOMOC ON)
target_include_directories(sparsedg_studio_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Qt and VTK are imported targets: their headers are SYSTEM includes, their warnings do not count.
target_link_libraries(sparsedg_studio_lib
  PUBLIC sparsedg sparsedg_gltf Qt6::Widgets Qt6::OpenGL Qt6::OpenGLWidgets Qt6::Charts ${VTK_LIBRARIES}
  PRIVATE sparsedg_warnings)
# The bundled example is found in the source tree when running from the build tree and in
# ${CMAKE_INSTALL_DATADIR}/sparsedg/example once installed.
# The paths are defined for the three files that look for them: a path of the checkout on every
# file's compile line makes ccache miss from a clone elsewhere.
target_compile_definitions(sparsedg_studio_lib PRIVATE SPARSEDG_VERSION="${PROJECT_VERSION}")
set(studio_paths
  SPARSEDG_EXAMPLE_SOURCE_DIR="${PROJECT_SOURCE_DIR}/resources/example"
  SPARSEDG_EXAMPLE_INSTALL_DIR="${CMAKE_INSTALL_FULL_DATADIR}/sparsedg/example"
  SPARSEDG_BUILD_BIN_DIR="${CMAKE_BINARY_DIR}/bin"
  SPARSEDG_INSTALL_BIN_TO_DATA="../${CMAKE_INSTALL_DATADIR}/sparsedg/example"
  SPARSEDG_DOCS_SOURCE_DIR="${PROJECT_SOURCE_DIR}/docs"
  SPARSEDG_DOCS_INSTALL_DIR="${CMAKE_INSTALL_FULL_DOCDIR}")
set_source_files_properties(startup/example_locator.cpp document/file_controller.cpp window/help_menu.cpp
  PROPERTIES COMPILE_DEFINITIONS "${studio_paths}")
# Without this the OpenGL factory overrides are missing and nothing renders.
vtk_module_autoinit(TARGETS sparsedg_studio_lib MODULES ${VTK_LIBRARIES})

add_executable(sparsedg_studio main.cpp)
set_target_properties(sparsedg_studio PROPERTIES
  OUTPUT_NAME sparsedg-studio
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_link_libraries(sparsedg_studio PRIVATE sparsedg_studio_lib sparsedg_warnings)
vtk_module_autoinit(TARGETS sparsedg_studio MODULES ${VTK_LIBRARIES})

install(TARGETS sparsedg_studio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Help > User Guide and Documentation Folder open these.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/example/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/sparsedg/example)
