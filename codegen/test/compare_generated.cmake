# ctest script: regenerate a model into a scratch folder and require it to
# equal the checked-in copy byte for byte.
#   cmake -DCODEGEN=... -DURDF=... -DCONFIG=... -DNAME=... -DCHECKED_IN=... -DSCRATCH=... -P compare_generated.cmake
file(REMOVE_RECURSE "${SCRATCH}")
execute_process(COMMAND "${CODEGEN}" generate --urdf "${URDF}" --config "${CONFIG}" --name "${NAME}"
                        --out "${SCRATCH}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "wbc-codegen failed (${rc})")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" -E compare_files "${SCRATCH}/${NAME}_model.hpp" "${CHECKED_IN}"
                RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "${CHECKED_IN} differs from fresh generator output ${SCRATCH}/${NAME}_model.hpp: "
                      "regenerate it (docs/readme-codegen.md, 'Adding a robot')")
endif()
message(STATUS "${CHECKED_IN} equals fresh output")
