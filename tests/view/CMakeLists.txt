# isee/view: replay recordings and their page data, page assembly, run histories.
isee_add_test(test_view LABELS view TIMEOUT 300 SOURCES replay_data_test.cpp page_test.cpp run_history_test.cpp
              LIBS isee_view hinton_io)
