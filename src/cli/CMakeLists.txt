# ppcbed_cli: scenario → prepared run → outputs, and the subcommands. The executable is thin.
add_library(ppcbed_cli
  commands.cc
  model_cache.cc
  prepared_run.cc
  run_outputs.cc
  run_table.cc
  paper_command.cc
)
target_include_directories(ppcbed_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppcbed_cli PUBLIC ppcbed_core ppcbed_controllers PRIVATE nlohmann_json::nlohmann_json CLI11::CLI11)
target_compile_definitions(ppcbed_cli PRIVATE PPCBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(ppcbed_cli PRIVATE ${PPCBED_WARNINGS})

add_executable(ppcbed main.cc)
target_link_libraries(ppcbed PRIVATE ppcbed_cli)
set_target_properties(ppcbed PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
