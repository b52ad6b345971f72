# Image tests of the paper's figures: offscreen, no display needed. Goldens in golden/, blessed
# under the default backend (OSMesa) with scripts/bless-goldens.sh (see test_figure_goldens.cpp);
# the golden test runs once more under EGL (riemlab_test_under_egl, tests/render/CMakeLists.txt):
# EGL's pictures must match the same goldens within the same tolerance.
riemlab_add_test(figures_caption_test test_figure_captions.cpp LIBS riemlab_figures LABELS figures)
riemlab_add_test(figures_golden_test test_figure_goldens.cpp LIBS riemlab_figures
                 LABELS figures)
riemlab_test_under_egl(figures_golden_test figures)
riemlab_add_test(figures_cli_test test_figures_cli.cpp LIBS riemlab_figures LABELS figures)
target_compile_definitions(figures_cli_test PRIVATE RIEMLAB_BINARY="$<TARGET_FILE:riemlab>")
add_dependencies(figures_cli_test riemlab)
riemlab_add_test(figures_bimanual_test test_bimanual_figures.cpp LIBS riemlab_figures
                 LABELS figures bimanual)
riemlab_add_test(figures_label_test test_label_layout.cpp LIBS riemlab_figures LABELS figures)
riemlab_add_test(figures_defects_test test_figure_defects.cpp LIBS riemlab_figures LABELS figures)
riemlab_add_test(figures_style_test test_figure_style.cpp LIBS riemlab_figures LABELS figures)
riemlab_add_test(figures_fixes_test test_figure_fixes.cpp test_product_likelihood.cpp LIBS riemlab_figures
                 LABELS figures)
riemlab_add_test(figures_writer_queue_test test_figure_writer_queue.cpp LIBS riemlab_figures LABELS figures)
riemlab_add_test(figures_config_checks_test SANITIZE test_figure_config_checks.cpp LIBS riemlab_figures LABELS figures)
# The figures beyond the paper (s2_tracking, spd_gmr), checked as the paper's are.
riemlab_add_test(figures_beyond_paper_test test_beyond_paper_figures.cpp LIBS riemlab_figures LABELS figures)
