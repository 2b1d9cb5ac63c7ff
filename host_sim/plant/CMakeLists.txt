# Series-elastic joint plant model shared by the joint-firmware tests and the
# simulator's virtual joint boards. Header only, any Scalar; builds everywhere.
add_library(wbc_sim_plant INTERFACE)
add_library(wbc::sim_plant ALIAS wbc_sim_plant)
target_include_directories(wbc_sim_plant INTERFACE "${PROJECT_SOURCE_DIR}")

wbc_add_gtest(sim_plant_sea_test SOURCES test/series_elastic_plant_test.cpp LIBS wbc::sim_plant)
