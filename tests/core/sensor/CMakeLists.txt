wirecal_add_test(test_sensor core.sensor
  SOURCES RegistersTest.cpp SensorConfigTest.cpp ModbusTcpTest.cpp RtuTest.cpp PollerTest.cpp
  LIBS WireCal::sensor WireCal::test_support PkgConfig::MODBUS)
