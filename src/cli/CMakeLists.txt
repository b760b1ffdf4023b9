# ppcbed_cli: scenario → prepared run → outputs, and the subcommands. The executable is thin.
add_library(ppcbed_cli
  commands.cc
  compare_command.cc
  heat_map.cc
  model_cache.cc
  sweep_command.cc
  sweep_grid.cc
  trace_plot.cc
  prepared_run.cc
  run_outputs.cc
  run_table.cc
  paper_command.cc
  progress_bar.cc
)
target_include_directories(ppcbed_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(ppcbed_cli SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR})
target_link_libraries(ppcbed_cli PUBLIC ppcbed_core ppcbed_controllers ppcbed_render PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(ppcbed_cli PRIVATE PPCBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(ppcbed_cli PRIVATE ${PPCBED_WARNINGS})

add_executable(ppcbed main.cc)
target_link_libraries(ppcbed PRIVATE ppcbed_cli)
set_target_properties(ppcbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
