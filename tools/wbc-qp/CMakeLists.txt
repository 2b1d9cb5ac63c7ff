# wbc-qp: solve a QP from a QPS/MPS or dense text file and print JSON.
# The readers are a host library (they throw ParseError with file:line).
find_package(nlohmann_json REQUIRED)

add_library(wbc_qp_files STATIC qp_file.cpp qps_reader.cpp dense_text_reader.cpp)
add_library(wbc::qp_files ALIAS wbc_qp_files)
target_include_directories(wbc_qp_files PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(wbc_qp_files PUBLIC wbc::control_qp_instances wbc::eigen PRIVATE wbc::warnings)

add_executable(wbc-qp main.cpp)
target_link_libraries(wbc-qp PRIVATE wbc::qp_files nlohmann_json::nlohmann_json wbc::warnings)

add_subdirectory(test)
