raylab_add_suite(trace test_trace.c)
raylab_add_suite(antialias test_antialias.c)
raylab_add_suite(extremes test_extremes.c)
raylab_add_suite(rows_apart test_rows_apart.c)
