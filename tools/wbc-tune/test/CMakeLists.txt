wbc_add_gtest(wbc_tune_test SOURCES tuning_test.cpp LIBS wbc::tune wbc::teleop_files)
if(TARGET wbc_tune_test)
  target_compile_definitions(wbc_tune_test PRIVATE WBC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             WBC_TUNE_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

if(WBC_BUILD_TESTS AND NOT WBC_SANITIZED_BUILD)
  # End to end on tiny.yaml (one 1 s rollout per evaluation): the reference
  # run, the same run interrupted after fewer generations and resumed, and
  # the same run over 2 MPI ranks must write byte-identical fronts and
  # checkpoints. The reference run also writes report.md and must beat the
  # default on the training set (2 generations do on tiny.yaml).
  # Not in the sanitizer build: these cases check determinism and MPI
  # semantics, not memory safety, and with rollouts ~10x slower there they
  # took over 5 minutes of the CI's test phase; the units above (tuning file,
  # template, checkpoint, fork map, a rollout) run under ASan/UBSan.
  set(gens 2)
  set(report ON)
  math(EXPR resume_from "${gens} - 1")
  set(script ${CMAKE_CURRENT_SOURCE_DIR}/run_cli.cmake)
  set(file ${CMAKE_CURRENT_SOURCE_DIR}/tiny.yaml)
  set(out ${CMAKE_BINARY_DIR}/wbc_tune_cli)
  add_test(NAME wbc_tune_cli_reference
           COMMAND ${CMAKE_COMMAND} -DTUNE=$<TARGET_FILE:wbc-tune> -DFILE=${file} -DOUT=${out}/reference
                   -DGENS=${gens} -DREPORT=${report} -P ${script})
  set_tests_properties(wbc_tune_cli_reference PROPERTIES LABELS "unit" TIMEOUT 600 FIXTURES_SETUP wbc_tune_reference)
  if(report)
    set_tests_properties(wbc_tune_cli_reference PROPERTIES
                         PASS_REGULAR_EXPRESSION "not dominated by the default on the training set")
  endif()
  add_test(NAME wbc_tune_cli_resume
           COMMAND ${CMAKE_COMMAND} -DTUNE=$<TARGET_FILE:wbc-tune> -DFILE=${file} -DOUT=${out}/resume -DGENS=${gens}
                   -DRESUME_FROM=${resume_from} -DREF=${out}/reference -P ${script})
  set_tests_properties(wbc_tune_cli_resume PROPERTIES LABELS "unit" TIMEOUT 600 FIXTURES_REQUIRED wbc_tune_reference
                       PASS_REGULAR_EXPRESSION "same front as")
  find_program(WBC_MPIEXEC NAMES mpiexec mpirun)
  if(NOT MPI_C_FOUND)
    set(WBC_MPIEXEC "")  # wbc-tune was built without MPI: the case says SKIPPED
  endif()
  add_test(NAME wbc_tune_cli_mpi2
           COMMAND ${CMAKE_COMMAND} -DTUNE=$<TARGET_FILE:wbc-tune> -DFILE=${file} -DOUT=${out}/mpi2 -DGENS=${gens}
                   -DMPIEXEC=${WBC_MPIEXEC} -DRANKS=2 -DREF=${out}/reference -P ${script})
  set_tests_properties(wbc_tune_cli_mpi2 PROPERTIES LABELS "unit;mpi" TIMEOUT 600 FIXTURES_REQUIRED wbc_tune_reference
                       SKIP_REGULAR_EXPRESSION "SKIPPED" PASS_REGULAR_EXPRESSION "same front as|SKIPPED"
                       ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0;OMPI_MCA_mpi_warn_on_fork=0")
endif()
