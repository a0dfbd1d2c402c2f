wirecal_add_test(test_cli app.cli
  SOURCES CliTest.cpp
  LIBS WireCal::test_support WireCal::calib)
add_dependencies(test_cli wirecal-cli)
