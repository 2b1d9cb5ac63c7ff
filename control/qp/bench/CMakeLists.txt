wbc_add_benchmark(control_qp_bench SOURCES dual_active_set_bench.cpp LIBS wbc::control_qp)
