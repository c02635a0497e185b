# Your own controller, out of the elbench tree: one file, built against an
# installed elbench (cmake --install build --prefix P), run through
# elbench's own command line.
#
#   cmake -S examples/custom_controller -B build-example -DCMAKE_PREFIX_PATH=P
#   cmake --build build-example
#   build-example/my-elbench run configs/pick_place.yaml \
#       --set 'controllers.9={type: pd_feedforward, Kp: [100, 100], Kd: [20, 20]}'
cmake_minimum_required(VERSION 3.18)
project(custom_controller LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(elbench 0.1 CONFIG REQUIRED)

add_executable(my-elbench pd_feedforward.cpp)
target_link_libraries(my-elbench PRIVATE elbench::cli)
