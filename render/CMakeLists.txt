# ppcbed_render: every figure and video. OSMesa off-screen rendering of runs (scene + plots)
# into H.264 MP4, the run plot (plot.png) and the sweep heat maps, drawn with OpenCV.
# OSMesa only, never EGL: MuJoCo's GL loader would pick EGL first and fail without a display.
add_library(ppcbed_render
  envelope_plots.cc
  heat_map.cc
  mp4_writer.cc
  osmesa_context.cc
  plot_panel.cc
  scene_view.cc
  trace_feed.cc
  trace_plot.cc
  video_layout.cc
  video_recorder.cc
)
find_path(OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(OSMESA_LIBRARY OSMesa REQUIRED)
target_include_directories(ppcbed_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(ppcbed_render SYSTEM PUBLIC ${OPENCV_INCLUDE_DIR} PRIVATE ${OSMESA_INCLUDE_DIR})
target_link_libraries(ppcbed_render PUBLIC ppcbed_run ${OPENCV_LIBRARIES} PRIVATE ${OSMESA_LIBRARY})
target_compile_options(ppcbed_render PRIVATE ${PPCBED_WARNINGS})
