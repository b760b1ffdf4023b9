# ppcbed_core, the ground floor: MuJoCo ownership and error routing, the plants, time signals,
# the controller interface and declared outputs, the sampled and continuous loops, trace and
# file output, YAML reading. Everything above links it; it links nothing of ppcbed.
add_library(ppcbed_core
  actuator_channel.cc
  background_trace_sink.cc
  closed_loop_recorder.cc
  continuous_integrators.cc
  csv.cc
  expression.cc
  straight_line_program.cc
  child_process.cc
  compile_settings.cc
  program_cache.cc
  program_compiler.cc
  symbolic_scalar.cc
  tiered_program.cc
  mujoco_error.cc
  mujoco_handles.cc
  mujoco_plant.cc
  number_format.cc
  ode_plant.cc
  output_file.cc
  output_layout.cc
  run_metrics.cc
  sensor_channel.cc
  signals.cc
  simulation.cc
  trace_reader.cc
  trace_writer.cc
  yaml_section.cc
  yardstick.cc
)
target_include_directories(ppcbed_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(Boost 1.74 REQUIRED)
find_package(SUNDIALS 6 REQUIRED)
find_package(OpenSSL 3 REQUIRED COMPONENTS Crypto)  # SHA-256 of the program cache's keys and objects
target_link_libraries(ppcbed_core PUBLIC mujoco::mujoco Eigen3::Eigen yaml-cpp PRIVATE OpenSSL::Crypto Boost::headers SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
target_compile_options(ppcbed_core PRIVATE ${PPCBED_WARNINGS})
# The compiler a TieredProgram compiles with (as C: tiered_program.h), unless settings say.
target_compile_definitions(ppcbed_core PRIVATE PPCBED_C_COMPILER="${CMAKE_CXX_COMPILER}")
target_link_libraries(ppcbed_core PRIVATE ${CMAKE_DL_LIBS})
