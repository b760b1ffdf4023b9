# ppcbed_run, run assembly: scenario file → prepared run (model, plant, controller, options),
# the shared model cache, and a run's folder (resolved scenario, trace, summary). The one entry
# point the command line, the benchmarks and the fuzz target use.
add_library(ppcbed_run
  folder_lock.cc
  model_cache.cc
  prepared_run.cc
  run_folder.cc
  scenario.cc
  scenario_reader.cc
  summary_json.cc
)
target_include_directories(ppcbed_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ppcbed_run PUBLIC ppcbed_controllers nlohmann_json::nlohmann_json)
target_compile_options(ppcbed_run PRIVATE ${PPCBED_WARNINGS})
