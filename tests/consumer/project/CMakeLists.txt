# A user's project: uses the installed package only.
cmake_minimum_required(VERSION 3.25)
project(contour_consumer LANGUAGES C CXX)

find_package(contour 0.1 REQUIRED)

add_executable(consumer_c main.c)
target_link_libraries(consumer_c PRIVATE contour::contour)
set_target_properties(consumer_c PROPERTIES C_STANDARD 99)

add_executable(consumer_cpp main.cpp)
target_link_libraries(consumer_cpp PRIVATE contour::core)
