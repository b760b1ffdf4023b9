# ppcbed_core: MuJoCo ownership and error routing, the plant, signals, scenarios, the
# simulation loop and its outputs. Controllers plug in through controllers/controller.h.
add_library(ppcbed_core
  csv_trace.cc
  mujoco_error.cc
  mujoco_handles.cc
  mujoco_plant.cc
  ode_plant.cc
  continuous_integrators.cc
  scenario.cc
  signals.cc
  simulation.cc
  yaml_section.cc
)
target_include_directories(ppcbed_core PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${PROJECT_SOURCE_DIR}/controllers)
find_package(Boost 1.74 REQUIRED)
find_package(SUNDIALS 6 REQUIRED)
target_link_libraries(ppcbed_core PUBLIC mujoco::mujoco Eigen3::Eigen yaml-cpp PRIVATE Boost::headers SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunlinsoldense_shared SUNDIALS::sunmatrixdense_shared)
target_compile_options(ppcbed_core PRIVATE ${PPCBED_WARNINGS})
