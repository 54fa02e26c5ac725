# Tests of app/report_page: the page drawn in-process (a QGuiApplication on
# the offscreen platform) from recordings `ronny mission --record` made,
# whole, cut and damaged: every text fits, the words say what the recording
# holds, and the page is the same paper in a light and a dark palette.
add_executable(report_page_tests report_page_test.cpp gui_test_main.cpp)
target_link_libraries(report_page_tests PRIVATE ronny::report_page ronny_recording_test_files ronny_test_process
                                                GTest::gtest)
target_compile_definitions(report_page_tests PRIVATE
  RONNY_CLI_PATH="$<TARGET_FILE:ronny>"
  RONNY_MAZES_DIR="${PROJECT_SOURCE_DIR}/resources/mazes")
ronny_warnings(report_page_tests)
ronny_test_output_folder(report_page_tests)
add_dependencies(report_page_tests ronny)
ronny_discover_tests(report_page_tests PROPERTIES ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
