# Your own controller, out of the elbench tree: one file (pd_feedforward.hpp),
# built against an installed elbench (cmake --install build --prefix P) two
# ways: a program that is elbench's command line with the law added, and a
# plugin that the installed elbench loads.
#
#   cmake -S examples/custom_controller -B build-example -DCMAKE_PREFIX_PATH=P
#   cmake --build build-example
#   build-example/my-elbench run configs/pick_place.yaml \
#       --set 'controllers.+={type: pd_feedforward, Kp: [100, 100], Kd: [20, 20]}'
#   P/bin/elbench run configs/pick_place.yaml --plugin build-example/libpd_feedforward_plugin.so \
#       --set 'controllers.+={type: pd_feedforward}'
cmake_minimum_required(VERSION 3.18)
project(custom_controller LANGUAGES CXX)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(elbench 0.2 CONFIG REQUIRED)

add_executable(my-elbench my_elbench.cpp)
target_link_libraries(my-elbench PRIVATE elbench::cli)

# A plugin links the headers only: its calls resolve to the elbench that loads it.
add_library(pd_feedforward_plugin MODULE plugin.cpp)
target_link_libraries(pd_feedforward_plugin PRIVATE elbench::plugin_api)
