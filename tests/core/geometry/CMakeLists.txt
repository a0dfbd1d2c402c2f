wirecal_add_test(test_geometry core.geometry
  SOURCES TransformTest.cpp ConventionsTest.cpp
  LIBS WireCal::geometry WireCal::test_support)
