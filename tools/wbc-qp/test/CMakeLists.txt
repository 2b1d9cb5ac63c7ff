wbc_add_gtest(tools_wbc_qp_qps_reader_test SOURCES qps_reader_test.cpp LIBS wbc::qp_files)
wbc_add_gtest(tools_wbc_qp_dense_text_reader_test SOURCES dense_text_reader_test.cpp LIBS wbc::qp_files)
wbc_add_gtest(tools_wbc_qp_maros_meszaros_test SOURCES maros_meszaros_test.cpp LIBS wbc::qp_files)
if(TARGET tools_wbc_qp_maros_meszaros_test)
  target_compile_definitions(tools_wbc_qp_maros_meszaros_test PRIVATE
                             WBC_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")
endif()

# The executable end to end: a Maros-Meszaros file solves to its reference,
# and a malformed file fails with its line number.
if(WBC_BUILD_TESTS AND EXISTS "${PROJECT_SOURCE_DIR}/../shared/qp/maros_meszaros/HS21.QPS")
  add_test(NAME wbc_qp_cli_solves_hs21
           COMMAND wbc-qp "${PROJECT_SOURCE_DIR}/../shared/qp/maros_meszaros/HS21.QPS")
  set_tests_properties(wbc_qp_cli_solves_hs21 PROPERTIES LABELS "unit"
                       PASS_REGULAR_EXPRESSION "\"status\": \"optimal\",[^}]*\"objective\": -99\\.9(6|59)")
endif()
if(WBC_BUILD_TESTS)
  add_test(NAME wbc_qp_cli_reports_line_of_bad_file
           COMMAND wbc-qp "${CMAKE_CURRENT_SOURCE_DIR}/data/bad_bound.qps")
  set_tests_properties(wbc_qp_cli_reports_line_of_bad_file PROPERTIES LABELS "unit" WILL_FAIL FALSE
                       PASS_REGULAR_EXPRESSION "bad_bound\\.qps:10: unknown bound type 'UX'")
endif()
