# ppcbed_cli, the top floor: one file per subcommand (<name>_command.cc, listed in
# subcommands.h) and the small layer they share (exit codes, stop signals, video flags,
# progress, running several runs with a video). The executable is thin.
add_library(ppcbed_cli
  cache_command.cc
  cli_app.cc
  compare_command.cc
  exit_codes.cc
  html_report.cc
  league_command.cc
  league_suite.cc
  league_table.cc
  list_command.cc
  markdown_html.cc
  ordered_row_writer.cc
  paper_ablations.cc
  paper_claims.cc
  paper_figures.cc
  paper_command.cc
  paper_runner.cc
  plot_command.cc
  progress_bar.cc
  reports.cc
  run_command.cc
  run_execution.cc
  stop_signal.cc
  sweep_command.cc
  sweep_controllers.cc
  sweep_grid.cc
  sweep_heat_maps.cc
  sweep_merge_command.cc
  sweep_rows.cc
  table_command.cc
  video_flags.cc
)
target_include_directories(ppcbed_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppcbed_cli PUBLIC ppcbed_render PRIVATE CLI11::CLI11)
target_compile_definitions(ppcbed_cli PRIVATE PPCBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(ppcbed_cli PRIVATE ${PPCBED_WARNINGS})

add_executable(ppcbed main.cc)
target_link_libraries(ppcbed PRIVATE ppcbed_cli)
set_target_properties(ppcbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
