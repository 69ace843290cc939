# MPI sweeps (only with -DISOLAYOUT_MPI=ON; docs/mpi.md).
#   sweep_mpi.<case>       `isolayout sweep` under mpiexec (tests/sweep_mpi.sh):
#                          results byte-identical to the threaded --jobs 1 run
#                          on 1-4 ranks, resumed after SIGKILL / SIGTERM /
#                          Ctrl-C, refusals printed once.  The threaded
#                          reference runs are a fixture the others share.
#   test_sweep_mpi.<case>  iso_sweep_run_mpi() itself (tests/test_sweep_mpi.c)
#                          on the number of ranks after the '@'.
if(ISOLAYOUT_MPI)
  set(ISO_MPIEXEC_FLAGS)
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE ISO_MPIEXEC_VERSION
                  ERROR_QUIET)
  if(ISO_MPIEXEC_VERSION MATCHES "Open MPI|OpenRTE")
    set(ISO_MPIEXEC_FLAGS --oversubscribe) # more ranks than cores
  endif()
  # Open MPI refuses root (CI, chroots) without these; harmless otherwise.
  set(ISO_MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)

  set(ISO_SWEEP_MPI_REF ${CMAKE_CURRENT_BINARY_DIR}/sweep_mpi_ref)
  set(ISO_SWEEP_MPI_CASES np1 np2 np3 np4 grid_np3 resume_after_kill sigterm_every_rank
      sigterm_optimize sigint_mpiexec other_sweep_refused ranks_differ_refused bad_file_one_message)
  foreach(c reference ${ISO_SWEEP_MPI_CASES})
    add_test(NAME sweep_mpi.${c}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_mpi.sh $<TARGET_FILE:isolayout_cli>
              ${PROJECT_SOURCE_DIR} ${MPIEXEC_EXECUTABLE} ${ISO_SWEEP_MPI_REF} ${c})
    set_tests_properties(sweep_mpi.${c} PROPERTIES TIMEOUT 180 LABELS sweep_mpi
                         RESOURCE_LOCK sweep_mpi_cores)
    if(c STREQUAL "reference")
      set_tests_properties(sweep_mpi.${c} PROPERTIES FIXTURES_SETUP sweep_mpi_ref)
    else()
      set_tests_properties(sweep_mpi.${c} PROPERTIES FIXTURES_REQUIRED sweep_mpi_ref)
    endif()
  endforeach()

  add_executable(test_sweep_mpi test_sweep_mpi.c)
  target_link_libraries(test_sweep_mpi PRIVATE isolayout MPI::MPI_C m)
  target_include_directories(test_sweep_mpi PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(test_sweep_mpi PRIVATE ${ISO_WARNINGS} ${ISO_FPFLAGS})
  target_compile_definitions(test_sweep_mpi PRIVATE ISO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  foreach(cn one_rank_equals_threads@1 stop_on_rank0_then_resume@1 stop_on_rank0_then_resume@3
             stop_before_start@3 bad_argument_agreed@2)
    string(REPLACE "@" ";" parts ${cn})
    list(GET parts 0 c)
    list(GET parts 1 n)
    add_test(NAME test_sweep_mpi.${c}@${n}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} ${ISO_MPIEXEC_FLAGS}
              ${MPIEXEC_PREFLAGS} $<TARGET_FILE:test_sweep_mpi> ${MPIEXEC_POSTFLAGS} ${c})
    set_tests_properties(test_sweep_mpi.${c}@${n} PROPERTIES TIMEOUT 120 LABELS sweep_mpi
      ENVIRONMENT "${ISO_MPI_ENV}" RESOURCE_LOCK sweep_mpi_cores)
  endforeach()
endif()
