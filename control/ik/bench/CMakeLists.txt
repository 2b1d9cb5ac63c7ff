wbc_add_benchmark(ik_estimation_bench SOURCES ik_estimation_bench.cpp
                  LIBS wbc::control_ik_default_robot wbc::control_estimation_default_robot)
