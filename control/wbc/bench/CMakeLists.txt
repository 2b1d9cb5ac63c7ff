# benchmark: see wbc_tick_benchmark
