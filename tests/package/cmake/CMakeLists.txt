# A consumer of an installed isolayout through its CMake package:
#   cmake -S tests/package/cmake -B B -DCMAKE_PREFIX_PATH=PREFIX
cmake_minimum_required(VERSION 3.20)
project(isolayout_consumer_cmake LANGUAGES C)
find_package(isolayout 0.1 CONFIG REQUIRED)
add_executable(consumer_cmake ../consumer.c)
target_link_libraries(consumer_cmake PRIVATE isolayout::isolayout m)
