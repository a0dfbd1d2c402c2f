# The PDF report, read back with poppler's pdftotext (an independent PDF reader).
find_program(WIRECAL_PDFTOTEXT pdftotext REQUIRED)
add_executable(test_report main.cpp ReportTest.cpp)
target_link_libraries(test_report PRIVATE WireCal::report WireCal::store WireCal::exporters WireCal::test_scene
  Catch2::Catch2 Qt6::Gui WireCal::flags)
target_compile_definitions(test_report PRIVATE WIRECAL_PDFTOTEXT="${WIRECAL_PDFTOTEXT}")
catch_discover_tests(test_report TEST_PREFIX "core.report: " PROPERTIES LABELS core.report)
