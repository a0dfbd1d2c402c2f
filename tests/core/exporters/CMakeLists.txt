wirecal_add_test(test_exporters core.exporters
  SOURCES ExportersTest.cpp TargetsTest.cpp
  LIBS WireCal::exporters WireCal::session WireCal::test_support)
