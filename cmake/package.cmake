# The installable package (included from CMakeLists.txt after the targets):
#   - include/isolayout/version.h, generated from project(VERSION), the one
#     place the version is written;
#   - the shared library's SONAME;
#   - isolayout_internal, what the tests link: the library with its internal
#     (iso__, hidden) symbols.  In a static build that is the library itself;
#     in a shared build, whose iso__ symbols are hidden, a static copy built
#     from the same sources with the same settings;
#   - cmake --install: the library, the CLI, the headers,
#     lib/cmake/isolayout/isolayout{Config,ConfigVersion,Targets}.cmake and
#     lib/pkgconfig/isolayout.pc.
# scripts/package-check.sh installs a build and compiles two programs against
# it from outside the tree, one through each file.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The version header.
set(ISO_GENERATED_INCLUDE ${PROJECT_BINARY_DIR}/include)
configure_file(${PROJECT_SOURCE_DIR}/cmake/version.h.in
               ${ISO_GENERATED_INCLUDE}/isolayout/version.h @ONLY)
target_include_directories(isolayout PUBLIC $<BUILD_INTERFACE:${ISO_GENERATED_INCLUDE}>)

# A 0.x library may change its ABI with every minor version.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(ISO_SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
else()
  set(ISO_SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
set_target_properties(isolayout PROPERTIES SOVERSION ${ISO_SOVERSION})

# The library for the tests.  The copy takes everything the library's
# target says at generation time, so a source, option or dependency added
# to isolayout anywhere (the MPI block, another branch) reaches it too.
if(BUILD_SHARED_LIBS)
  add_library(isolayout_internal STATIC $<TARGET_PROPERTY:isolayout,SOURCES>)
  target_include_directories(isolayout_internal
    PUBLIC $<TARGET_PROPERTY:isolayout,INTERFACE_INCLUDE_DIRECTORIES>
    PRIVATE $<TARGET_PROPERTY:isolayout,INCLUDE_DIRECTORIES>)
  target_compile_options(isolayout_internal PRIVATE $<TARGET_PROPERTY:isolayout,COMPILE_OPTIONS>)
  target_compile_definitions(isolayout_internal PRIVATE $<TARGET_PROPERTY:isolayout,COMPILE_DEFINITIONS>)
  target_link_libraries(isolayout_internal PUBLIC $<TARGET_PROPERTY:isolayout,LINK_LIBRARIES>)
  target_link_options(isolayout_internal INTERFACE $<TARGET_PROPERTY:isolayout,INTERFACE_LINK_OPTIONS>)
else()
  add_library(isolayout_internal INTERFACE)
  target_link_libraries(isolayout_internal INTERFACE isolayout)
endif()
# Tests also call LAPACKE directly (direct complex solves).
target_link_libraries(isolayout_internal INTERFACE PkgConfig::LAPACKE)

# Install.
install(FILES ${ISO_GENERATED_INCLUDE}/isolayout/version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/isolayout)

set(ISO_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/isolayout)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/isolayoutConfig.cmake.in
  ${PROJECT_BINARY_DIR}/isolayoutConfig.cmake
  INSTALL_DESTINATION ${ISO_CMAKEDIR})
# 0.x: only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/isolayoutConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/isolayoutConfig.cmake
              ${PROJECT_BINARY_DIR}/isolayoutConfigVersion.cmake
        DESTINATION ${ISO_CMAKEDIR})

# isolayout.pc.  Its prefix is found from the file's own place
# (${pcfiledir}), so an install moved elsewhere still works.  A shared
# library's dependencies are Requires.private (needed only for
# `pkg-config --static`); a static library's are Requires, so the plain
# `pkg-config --cflags --libs isolayout` links either install.
set(ISO_PC_MODULES "lapacke yaml-0.1 plplot nlopt")
if(ISOLAYOUT_MPI)
  string(APPEND ISO_PC_MODULES " mpi-c")
endif()
set(ISO_PC_SYSLIBS "-lm -pthread ${CMAKE_DL_LIBS}")
if(CMAKE_DL_LIBS)
  set(ISO_PC_SYSLIBS "-lm -pthread -l${CMAKE_DL_LIBS}")
endif()
if(BUILD_SHARED_LIBS)
  set(ISO_PC_REQUIRES "")
  set(ISO_PC_REQUIRES_PRIVATE "${ISO_PC_MODULES}")
  set(ISO_PC_LIBS "")
  set(ISO_PC_LIBS_PRIVATE "${ISO_PC_SYSLIBS}")
else()
  set(ISO_PC_REQUIRES "${ISO_PC_MODULES}")
  set(ISO_PC_REQUIRES_PRIVATE "")
  set(ISO_PC_LIBS "${ISO_PC_SYSLIBS}")
  set(ISO_PC_LIBS_PRIVATE "")
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  message(FATAL_ERROR "isolayout.pc: CMAKE_INSTALL_LIBDIR must be relative to the prefix")
endif()
file(RELATIVE_PATH ISO_PC_PREFIX_FROM_PCDIR
     /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
string(REGEX REPLACE "/$" "" ISO_PC_PREFIX_FROM_PCDIR "${ISO_PC_PREFIX_FROM_PCDIR}")
configure_file(${PROJECT_SOURCE_DIR}/cmake/isolayout.pc.in
               ${PROJECT_BINARY_DIR}/isolayout.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/isolayout.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# The installed CLI of a shared build finds the library beside it
# ($prefix/bin -> $prefix/lib...), wherever the prefix is moved.
if(BUILD_SHARED_LIBS)
  file(RELATIVE_PATH ISO_BIN_TO_LIB /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_LIBDIR})
  set_target_properties(isolayout_cli PROPERTIES INSTALL_RPATH "$ORIGIN/${ISO_BIN_TO_LIB}")
endif()
