# ppcbed_render: every figure and video. OSMesa off-screen rendering of runs (scene + plots)
# into H.264 MP4 (OpenCV's videoio, in the module below); every figure (the run plot, heat
# maps, the paper's figures, the video's plot panels) drawn by cairo with Pango text
# (canvas.cc) as PNG, PDF or SVG.
# OSMesa only, never EGL: MuJoCo's GL loader would pick EGL first and fail without a display.
add_library(ppcbed_render
  canvas.cc
  envelope_plots.cc
  figure_grid.cc
  heat_map.cc
  mp4_writer.cc
  osmesa_context.cc
  plot_panel.cc
  scene_view.cc
  side_by_side.cc
  svg_writer.cc
  trace_feed.cc
  trace_plot.cc
  video_encoder.cc
  video_layout.cc
  video_recorder.cc
)
# OpenCV's videoio and what it pulls in (about 240 shared libraries, 0.27 s of loading per
# process) only in this module, which the first video loads (video_encoder.h): every other
# process — a run without a video, each test — starts without them.
add_library(ppcbed_videoio MODULE videoio_module.cc)
target_include_directories(ppcbed_videoio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(ppcbed_videoio SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
target_link_libraries(ppcbed_videoio PRIVATE ${OPENCV_videoio_LIBRARY} ${OPENCV_core_LIBRARY})
target_compile_options(ppcbed_videoio PRIVATE ${PPCBED_WARNINGS})
find_package(PkgConfig REQUIRED)
pkg_check_modules(PANGOCAIRO REQUIRED IMPORTED_TARGET GLOBAL pangocairo cairo-pdf cairo-png)  # GLOBAL: tests/png_pixels.h
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
target_include_directories(ppcbed_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(ppcbed_render SYSTEM PUBLIC ${OPENCV_INCLUDE_DIR} PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(ppcbed_render PUBLIC ppcbed_run ${OPENCV_core_LIBRARY} ${OPENCV_imgproc_LIBRARY}
                      PRIVATE PkgConfig::PANGOCAIRO ${CMAKE_DL_LIBS})
add_dependencies(ppcbed_render ppcbed_videoio)  # whatever links the renderer has the module built
# OSMesa is opened by the first GL context (osmesa_context.cc), not linked: its LLVM costs 0.07 s
# of loading per process.
target_compile_definitions(ppcbed_render PRIVATE PPCBED_VIDEOIO_MODULE="$<TARGET_FILE:ppcbed_videoio>"
                           PPCBED_OSMESA_LIBRARY="${OSMESA_LIBRARY}")
target_compile_options(ppcbed_render PRIVATE ${PPCBED_WARNINGS})
