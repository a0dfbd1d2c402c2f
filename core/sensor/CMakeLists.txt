add_library(wirecal_sensor STATIC
  Registers.cpp
  SensorConfig.cpp
  ModbusSensor.cpp
  Poller.cpp
  SimServer.cpp
  DemoCell.cpp)
add_library(WireCal::sensor ALIAS wirecal_sensor)
target_include_directories(wirecal_sensor PUBLIC ${PROJECT_SOURCE_DIR}/core)
# libmodbus stays inside this layer (no libmodbus type in a public header); Qt Core only for the JSON
# of presets and scenes.
find_package(Threads REQUIRED)
target_link_libraries(wirecal_sensor PUBLIC Threads::Threads
                                     PRIVATE PkgConfig::MODBUS Qt6::Core WireCal::flags)
