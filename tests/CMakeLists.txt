include(GoogleTest)

# One test executable per source folder, mirroring the layout.
function(ppcbed_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ppcbed_cli ppcbed_fuzz_input GTest::gtest_main nlohmann_json::nlohmann_json)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    PPCBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    PPCBED_EXECUTABLE="$<TARGET_FILE:ppcbed>"
    PPCBED_TEST_C_COMPILER="${CMAKE_CXX_COMPILER}")
  target_compile_options(${name} PRIVATE ${PPCBED_WARNINGS})
  # Each test file is its own program text (its helpers and constants repeat names across
  # files), so tests stay out of a unity build (the Makefile's, for the libraries).
  set_target_properties(${name} PROPERTIES UNITY_BUILD OFF)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 30 PROPERTIES ENVIRONMENT "${PPCBED_TEST_ENVIRONMENT}")
endfunction()

ppcbed_test(core_tests
  src/mujoco_error_test.cc
  src/mujoco_plant_test.cc
  src/pendulum_model_test.cc
  src/msd_lag_model_test.cc
  src/msd_friction_model_test.cc
  src/flexible_joint_model_test.cc
  src/signals_test.cc
  src/simulation_test.cc
  src/yaml_section_test.cc
  src/continuous_integrators_test.cc
  src/dual_test.cc
  src/symbolic_scalar_test.cc
  src/tiered_program_test.cc
  src/expression_test.cc
  src/sensor_channel_test.cc
  src/actuator_channel_test.cc
  src/parameter_change_test.cc
  src/yardstick_test.cc
  src/background_trace_sink_test.cc
)
ppcbed_test(run_tests
  run/scenario_test.cc
  run/scenario_fields_test.cc
  run/scenario_fuzz_regressions_test.cc
  run/prepared_run_test.cc
  run/paper_msd_test.cc
  run/cross_engine_test.cc
  run/paper_claims_test.cc
  run/higher_order_test.cc
  run/pendulum_scenarios_test.cc
  run/msd_lag_scenarios_test.cc
  run/msd_friction_scenarios_test.cc
  run/stressor_runs_test.cc
  run/flexible_joint_scenarios_test.cc
  run/spec_runs_test.cc
)
ppcbed_test(controllers_tests
  controllers/saturated_pid_test.cc
  controllers/low_complexity_ppc_test.cc
  controllers/funnel_controller_test.cc
  controllers/funnel_math_test.cc
  controllers/backstepping_recursion_test.cc
  controllers/decay_envelope_test.cc
  controllers/ppc_backstepping_test.cc
  controllers/gamma_product_test.cc
  controllers/lyapunov_identity_test.cc
  controllers/theorem1_test.cc
)
ppcbed_test(render_tests
  render/scene_view_test.cc
  render/envelope_plots_test.cc
)
ppcbed_test(cli_tests
  cli/bad_input_corpus_test.cc
  cli/adversarial_pass3_test.cc
  cli/ppcbed_cli_test.cc
  cli/figure_test.cc
  cli/report_test.cc
  cli/run_failures_test.cc
  cli/sweep_test.cc
  cli/league_test.cc
)
# The tests that decode MP4 files, the only ones that link OpenCV's videoio (and its 240
# libraries, 0.27 s of loading per test process; render/video_encoder.h).
ppcbed_test(video_tests
  render/mp4_writer_test.cc
  render/video_recorder_test.cc
  cli/video_cli_test.cc
)
add_dependencies(cli_tests ppcbed)
add_dependencies(video_tests ppcbed)
add_dependencies(run_tests ppcbed)
target_include_directories(cli_tests SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(cli_tests PRIVATE PkgConfig::PANGOCAIRO)  # png_pixels.h
target_include_directories(video_tests SYSTEM PRIVATE ${OPENCV_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/src/cli)
target_link_libraries(video_tests PRIVATE ${OPENCV_videoio_LIBRARY})
