wirecal_add_test(test_calib core.calib
  SOURCES StatisticsTest.cpp MultilaterationTest.cpp ToolFrameTest.cpp RegistrationTest.cpp
          JointSolverTest.cpp CalibrationTest.cpp PaperDataTest.cpp MessageTest.cpp UncertaintyTest.cpp SmallLinalgTest.cpp TcpCalibrationTest.cpp GuidanceTest.cpp TaskGroupTest.cpp WireOffsetTest.cpp
  LIBS WireCal::calib WireCal::session WireCal::test_support)
