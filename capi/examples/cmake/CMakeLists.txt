# A C++17 program found and linked through find_package(vzorek), as an engine would:
#   cmake -S capi/examples/cmake -B build -DCMAKE_PREFIX_PATH=<where capi/install.sh put it>
cmake_minimum_required(VERSION 3.16)
project(vzorek_cmake_example LANGUAGES CXX)

find_package(vzorek 0.1 REQUIRED)

foreach(kind shared static)
  add_executable(quickstart_cpp_${kind} quickstart.cpp)
  target_compile_features(quickstart_cpp_${kind} PRIVATE cxx_std_17)
  target_compile_options(quickstart_cpp_${kind} PRIVATE -Wall -Wextra -Werror -pedantic)
endforeach()
target_link_libraries(quickstart_cpp_shared PRIVATE vzorek::vzorek)
target_link_libraries(quickstart_cpp_static PRIVATE vzorek::vzorek_static)
