cmake_minimum_required(VERSION 3.20)
project(isolayout VERSION 0.1.0 LANGUAGES C)

option(ISOLAYOUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ISOLAYOUT_WERROR "Treat compiler warnings as errors" OFF)
option(ISOLAYOUT_TESTS "Build the test suite" ON)
option(ISOLAYOUT_MPI "Build the MPI sweep runner (isolayout sweep under mpirun/srun; docs/mpi.md)" OFF)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS ON) # strncasecmp, strdup-style POSIX calls

find_package(PkgConfig REQUIRED)
pkg_check_modules(LAPACKE REQUIRED IMPORTED_TARGET lapacke)
pkg_check_modules(LIBYAML REQUIRED IMPORTED_TARGET yaml-0.1)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
find_package(NLopt REQUIRED CONFIG)
find_package(Threads REQUIRED)

# The LAPACK and BLAS behind LAPACKE: the reference implementation (Debian's
# liblapack3 and libblas3, kept in their own directories for the
# alternatives system), found at run time through a DT_RPATH that also
# serves liblapacke's own dependencies.  For 6x6 problems it is as fast as
# OpenBLAS, takes no global lock (OpenBLAS serializes its buffer allocation,
# which held two sweep threads to 1.4x), and its bits do not depend on the
# CPU's BLAS kernels, so the committed results reproduce.  OFF: whatever
# libblas.so.3 / liblapack.so.3 the system's alternatives select.
option(ISOLAYOUT_REFERENCE_LAPACK "Run on the reference LAPACK/BLAS whatever the system's alternatives select" ON)
set(ISO_LAPACK_RPATH "")
if(ISOLAYOUT_REFERENCE_LAPACK)
  set(ISO_MULTIARCH_LIBDIR /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE})
  if(EXISTS ${ISO_MULTIARCH_LIBDIR}/lapack/liblapack.so.3 AND EXISTS ${ISO_MULTIARCH_LIBDIR}/blas/libblas.so.3)
    set(ISO_LAPACK_RPATH "${ISO_MULTIARCH_LIBDIR}/lapack:${ISO_MULTIARCH_LIBDIR}/blas")
    message(STATUS "isolayout: reference LAPACK/BLAS through RPATH ${ISO_LAPACK_RPATH}")
  else()
    message(WARNING "isolayout: no reference LAPACK/BLAS under ${ISO_MULTIARCH_LIBDIR}/{lapack,blas} "
                    "(Debian liblapack3, libblas3); using the system's default, with which "
                    "the results.* tests (bit-exact committed results) may fail")
  endif()
endif()

set(ISO_WARNINGS -Wall -Wextra -Wshadow -Wconversion -Wno-sign-conversion
    -Wstrict-prototypes -Wmissing-prototypes -Wpointer-arith -Wformat=2)
if(ISOLAYOUT_WERROR)
  list(APPEND ISO_WARNINGS -Werror)
endif()
# Committed results must reproduce bit for bit: no fused multiply-add
# contraction that depends on the compiler's mood.
set(ISO_FPFLAGS -ffp-contract=off)

if(ISOLAYOUT_SANITIZE)
  # float-cast-overflow: every float-to-integer conversion is checked
  # (a count from ceil() that does not fit is a bug, not a big number);
  # float-divide-by-zero: no division is meant to make an infinity.
  set(ISO_SAN -fsanitize=address,undefined,float-cast-overflow,float-divide-by-zero
      -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_compile_options(${ISO_SAN})
  add_link_options(${ISO_SAN})
endif()

# The library's layers, each calling only the ones above it in this list
# (README "Layout"; scripts/check-layers.sh fails on an include that
# reaches upward):
#   util    status codes, output directories, clocks and hashing
#   core    the model, the modal solve, responses, environment analyses
#   search  design variables, goals and objectives, the optimizer
#   io      YAML tree, the problem/design/environment readers, the writer
#   sweep   sweep files, cases, the journal, threaded and MPI runners
#   report  reports, summaries and pictures
set(ISO_LAYERS util core search io sweep report)
set(ISO_PRIVATE_INCLUDES)
foreach(layer IN LISTS ISO_LAYERS)
  list(APPEND ISO_PRIVATE_INCLUDES ${CMAKE_CURRENT_SOURCE_DIR}/src/${layer})
endforeach()

add_library(isolayout
  src/util/status.c
  src/util/version.c
  src/util/outdir.c
  src/util/files.c
  src/util/sort.c
  src/util/text.c
  src/util/wilson.c
  src/core/model.c
  src/core/mount.c
  src/core/model_mount.c
  src/core/sanity.c
  src/core/modal.c
  src/core/modal_update.c
  src/core/frames.c
  src/core/response.c
  src/core/transient.c
  src/core/environment.c
  src/core/env_kinds.c
  src/core/loads.c
  src/core/env_outputs.c
  src/core/force_curve.c
  src/search/design.c
  src/search/design_parts.c
  src/search/discrete.c
  src/search/objective.c
  src/search/optimize.c
  src/search/optimize_auto.c
  src/search/optimize_eval.c
  src/search/optimize_objective.c
  src/search/robust.c
  src/search/pareto.c
  src/io/yaml.c
  src/io/problem_read.c
  src/io/problem.c
  src/io/mount_read.c
  src/io/frame_read.c
  src/io/environment_read.c
  src/io/env_csv.c
  src/io/design_read.c
  src/io/design_goal_read.c
  src/io/design_objective_read.c
  src/io/design_settings_read.c
  src/io/part_read.c
  src/io/problem_write.c
  src/sweep/sweep.c
  src/sweep/sweep_read.c
  src/sweep/sweep_fields.c
  src/sweep/sweep_columns.c
  src/sweep/sweep_journal.c
  src/sweep/sweep_results.c
  src/sweep/sweep_worker.c
  src/sweep/sweep_run.c
  src/report/plot.c
  src/report/plot_child.c
  src/report/plot_layout.c
  src/report/plot_curves.c
  src/report/plot_env.c
  src/report/plot_env_draw.c
  src/report/plot_env_force.c
  src/report/plot_static.c
  src/report/sweep_baseline.c
  src/report/sweep_page.c
  src/report/sweep_report.c
  src/report/sweep_stats.c
  src/report/sweep_table.c
  src/report/plot_sweep.c
  src/report/plot_pareto.c
  src/report/pareto_report.c
  src/report/report_text.c
  src/report/optimize_report.c
  src/report/modes_report.c
  src/report/response_report.c
  src/report/html_page.c
)
# report.html inlines its script and style sheet (src/report/page.js,
# page.css) and three.js with its OrbitControls (Debian libjs-three): each
# is turned into a C array at build time (cmake/embed.cmake).  Without
# libjs-three the page says that its 3D view was not built in.
find_file(ISO_THREE_JS three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH)
find_file(ISO_ORBIT_JS OrbitControls.js PATHS /usr/share/javascript/three/examples/js/controls
          NO_DEFAULT_PATH)
if(NOT ISO_THREE_JS OR NOT ISO_ORBIT_JS)
  message(WARNING "isolayout: no three.js (Debian libjs-three, scripts/install-deps.sh): "
                  "report.html is written without its 3D view")
  set(ISO_THREE_JS ${CMAKE_CURRENT_SOURCE_DIR}/src/report/three_missing.js)
  set(ISO_ORBIT_JS ${CMAKE_CURRENT_SOURCE_DIR}/src/report/three_missing.js)
endif()
foreach(pair "page_js=src/report/page.js" "page_css=src/report/page.css"
             "three_js=${ISO_THREE_JS}" "orbit_js=${ISO_ORBIT_JS}")
  string(REPLACE "=" ";" pair "${pair}")
  list(GET pair 0 name)
  list(GET pair 1 in)
  get_filename_component(in "${in}" ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/embed/${name}.c)
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DIN=${in} -DOUT=${out} -DNAME=iso__${name}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
    DEPENDS ${in} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/embed.cmake
    COMMENT "Embedding ${name} for report.html")
  target_sources(isolayout PRIVATE ${out})
endforeach()
target_include_directories(isolayout
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${ISO_PRIVATE_INCLUDES})
target_link_libraries(isolayout PRIVATE PkgConfig::LAPACKE PkgConfig::LIBYAML PkgConfig::PLPLOT NLopt::nlopt Threads::Threads m ${CMAKE_DL_LIBS})
target_compile_options(isolayout PRIVATE ${ISO_WARNINGS} ${ISO_FPFLAGS})
set_target_properties(isolayout PROPERTIES C_VISIBILITY_PRESET hidden VERSION ${PROJECT_VERSION})
if(ISO_LAPACK_RPATH)
  # Every program of this build linked with the library (the CLI, tests,
  # benchmarks; the installed CLI keeps it).  DT_RPATH, not RUNPATH: only
  # DT_RPATH applies to the libraries liblapacke itself loads.  Not
  # exported: a user's program links as its own build decides.
  target_link_options(isolayout INTERFACE
    "$<BUILD_INTERFACE:LINKER:--disable-new-dtags>"
    "$<BUILD_INTERFACE:LINKER:-rpath,${ISO_LAPACK_RPATH}>")
endif()

add_executable(isolayout_cli
  src/cli/main.c
  src/cli/cli_util.c
  src/cli/cli_sweep.c
  src/cli/cli_search.c
  src/cli/cmd_modes.c
  src/cli/cmd_frf.c
  src/cli/cmd_bench.c
  src/cli/cmd_optimize.c
  src/cli/cmd_pareto.c
  src/cli/cmd_response.c
  src/cli/cmd_sweep.c
)
target_include_directories(isolayout_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/cli)
target_link_libraries(isolayout_cli PRIVATE isolayout m)
target_compile_options(isolayout_cli PRIVATE ${ISO_WARNINGS} ${ISO_FPFLAGS})
set_target_properties(isolayout_cli PROPERTIES OUTPUT_NAME isolayout)

# MPI sweeps: the library gets iso_sweep_run_mpi() (sweep_mpi.h), the CLI
# runs `isolayout sweep` on every rank when started by mpirun or srun.
if(ISOLAYOUT_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_sources(isolayout PRIVATE src/sweep/sweep_mpi.c)
  target_link_libraries(isolayout PRIVATE MPI::MPI_C)
  target_sources(isolayout_cli PRIVATE src/cli/cmd_sweep_mpi.c)
  target_link_libraries(isolayout_cli PRIVATE MPI::MPI_C)
  target_compile_definitions(isolayout_cli PRIVATE ISOLAYOUT_HAVE_MPI=1)
endif()

# Version header, SONAME, the tests' library, package files (cmake/package.cmake).
include(cmake/package.cmake)

install(TARGETS isolayout isolayout_cli EXPORT isolayoutTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set(ISO_HEADER_EXCLUDE)
if(NOT ISOLAYOUT_MPI)
  set(ISO_HEADER_EXCLUDE PATTERN sweep_mpi.h EXCLUDE) # declares what only an MPI build has
endif()
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} ${ISO_HEADER_EXCLUDE})
install(EXPORT isolayoutTargets NAMESPACE isolayout:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/isolayout)

if(ISOLAYOUT_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Benchmarks (programs, never tests).
add_executable(isolayout_bench_auto bench/bench_auto.c)
target_link_libraries(isolayout_bench_auto PRIVATE isolayout m)
target_compile_options(isolayout_bench_auto PRIVATE ${ISO_WARNINGS} ${ISO_FPFLAGS})
