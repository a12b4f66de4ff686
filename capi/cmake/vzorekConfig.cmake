# CMake package of vzorek's C ABI, for find_package(vzorek) after bash capi/install.sh PREFIX
# (this file lies in PREFIX/lib/cmake/vzorek). No downloads, no build: it only describes the
# installed libraries.
#
#   find_package(vzorek 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE vzorek::vzorek)          # libvzorek_c.so
#   target_link_libraries(app PRIVATE vzorek::vzorek_static)   # libvzorek_c.a
#
# Both targets carry the include directory (vzorek.h, C11; vzorek.hpp, C++17).
get_filename_component(_vzorek_prefix "${CMAKE_CURRENT_LIST_DIR}/../../.." ABSOLUTE)

set(vzorek_INCLUDE_DIR "${_vzorek_prefix}/include")
set(_vzorek_shared "${_vzorek_prefix}/lib/libvzorek_c.so")
set(_vzorek_static "${_vzorek_prefix}/lib/libvzorek_c.a")

if(NOT EXISTS "${vzorek_INCLUDE_DIR}/vzorek.h")
  set(vzorek_FOUND FALSE)
  set(vzorek_NOT_FOUND_MESSAGE "vzorek.h is missing from ${vzorek_INCLUDE_DIR}")
  return()
endif()

if(NOT TARGET vzorek::vzorek AND EXISTS "${_vzorek_shared}")
  add_library(vzorek::vzorek SHARED IMPORTED)
  set_target_properties(vzorek::vzorek PROPERTIES
    IMPORTED_LOCATION "${_vzorek_shared}"
    IMPORTED_SONAME "libvzorek_c.so"
    INTERFACE_INCLUDE_DIRECTORIES "${vzorek_INCLUDE_DIR}")
endif()

if(NOT TARGET vzorek::vzorek_static AND EXISTS "${_vzorek_static}")
  add_library(vzorek::vzorek_static STATIC IMPORTED)
  # What the Rust standard library inside the archive needs from the system
  # (rustc --print native-static-libs on Linux).
  set_target_properties(vzorek::vzorek_static PROPERTIES
    IMPORTED_LOCATION "${_vzorek_static}"
    INTERFACE_INCLUDE_DIRECTORIES "${vzorek_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "gcc_s;util;rt;pthread;m;dl;c")
endif()

if(NOT TARGET vzorek::vzorek AND NOT TARGET vzorek::vzorek_static)
  set(vzorek_FOUND FALSE)
  set(vzorek_NOT_FOUND_MESSAGE "neither libvzorek_c.so nor libvzorek_c.a is in ${_vzorek_prefix}/lib")
  return()
endif()

set(vzorek_FOUND TRUE)
unset(_vzorek_prefix)
unset(_vzorek_shared)
unset(_vzorek_static)
