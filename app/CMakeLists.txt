# app: the command line (and, later, the Dear ImGui front end). No pipeline math here.
add_executable(pipelens
  main.cpp
  cli_options.cpp
  cli_commands.cpp
  cli_scenes.cpp
  cli_shader_test.cpp
)
target_link_libraries(pipelens PRIVATE pipelens_model pipelens_model_shaders pipelens_gl pipelens_scene pipelens_lesson_check
                                       pipelens_shader_test_model)

# The Dear ImGui front end (app/gui): panels over a const trace and a selection,
# a GLFW window, and a headless OSMesa runner for --screenshot / --dump-inspector.
# ImGui's OpenGL3 backend is compiled here against the glad loader
# (IMGUI_IMPL_OPENGL_LOADER_CUSTOM; STACK.md), taking the place of the copy in
# libimgui.a, so the same backend draws under GLFW and under OSMesa.
find_package(glfw3 3.3 REQUIRED)
find_package(X11 REQUIRED)  # the GL engine's own display connection (gui/backend/glx_engine_context.h)
find_package(OpenGL REQUIRED COMPONENTS GLX)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(PIPELENS_IMGUI_OPENGL3 /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
add_library(pipelens_gui STATIC
  gui/session.cpp
  gui/latency_log.cpp
  gui/session_shaders.cpp
  gui/shader_editor.cpp
  gui/panels/shader_panel.cpp
  gui/inspector_view.cpp
  gui/gui_app.cpp
  gui/gui_app_commands.cpp
  gui/gui_app_student.cpp
  gui/gui_window.cpp
  gui/headless_ui.cpp
  gui/export.cpp
  gui/recent_files.cpp
  gui/student_work.cpp
  gui/line_view.cpp
  gui/line_record.cpp
  gui/panels/line_view_panel.cpp
  gui/panels/panel_common.cpp
  gui/panels/scene_view_panel.cpp
  gui/panels/stepper_panel.cpp
  gui/panels/vertex_table_panel.cpp
  gui/panels/raster_panel.cpp
  gui/panels/fragment_inspector_panel.cpp
  gui/panels/interpolation_panel.cpp
  gui/panels/parameters_panel.cpp
  gui/panels/lesson_panel.cpp
  gui/panels/lesson_markdown.cpp
  gui/panels/chart_panel.cpp
  gui/panels/predict_panel.cpp
  gui/backend/gui_gl.cpp
  gui/frame_skip.cpp
  gui/key_taps.cpp
  gui/backend/fonts.cpp
  gui/backend/osmesa_surface.cpp
  gui/backend/glx_engine_context.cpp
  ${PIPELENS_IMGUI_OPENGL3}
)
set_source_files_properties(${PIPELENS_IMGUI_OPENGL3} PROPERTIES
  COMPILE_DEFINITIONS IMGUI_IMPL_OPENGL_LOADER_CUSTOM
  COMPILE_OPTIONS "-include;glad/gl.h;-w")
target_include_directories(pipelens_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE /usr/include/imgui/backends)
target_compile_definitions(pipelens_gui PUBLIC PIPELENS_HAVE_LESSON)
target_link_libraries(pipelens_gui
  PUBLIC pipelens_model pipelens_model_shaders pipelens_gl pipelens_lesson pipelens_lesson_check pipelens_study PkgConfig::IMGUI
  PRIVATE pipelens_glad glfw PkgConfig::OSMESA X11::X11 OpenGL::GLX)
target_sources(pipelens PRIVATE gui/gui_run.cpp)
target_link_libraries(pipelens PRIVATE pipelens_gui)

# pipelens bench: the speed/accuracy study (issue 5) and --perf (issue 6).
target_sources(pipelens PRIVATE bench.cpp bench_study.cpp bench_perf.cpp)
target_link_libraries(pipelens PRIVATE pipelens_study)
