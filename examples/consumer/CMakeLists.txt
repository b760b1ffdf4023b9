# A project of its own that uses an installed ppcbed:
#   cmake --install build --prefix /opt/ppcbed
#   cmake -S examples/consumer -B consumer-build -DCMAKE_PREFIX_PATH=/opt/ppcbed && cmake --build consumer-build
# (tests/consumer_test.sh does exactly this from a clean install.)
cmake_minimum_required(VERSION 3.22)
project(ppcbed_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(ppcbed 0.1 REQUIRED)
add_executable(step_first_order step_first_order.cc)
target_link_libraries(step_first_order PRIVATE ppcbed::ppcbed)
