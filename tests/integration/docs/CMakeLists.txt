# The docs scripts: one colour per algorithm in every plot (no gnuplot run, no solves).
add_test(NAME docs.plot_colours COMMAND ${GNC_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_colours.py)
set_tests_properties(docs.plot_colours PROPERTIES LABELS integration TIMEOUT 60)
