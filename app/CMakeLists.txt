add_executable(wirecal-cli
  cli/main.cpp
  cli/Report.cpp
  cli/SensorCommand.cpp)
target_link_libraries(wirecal-cli PRIVATE WireCal::session WireCal::calib WireCal::sensor WireCal::exporters WireCal::flags)
install(TARGETS wirecal-cli RUNTIME DESTINATION bin)

add_executable(wirecal-bench bench/main.cpp bench/SensorBench.cpp)
target_link_libraries(wirecal-bench PRIVATE WireCal::session WireCal::calib WireCal::sensor WireCal::test_support WireCal::flags)
target_compile_definitions(wirecal-bench PRIVATE WIRECAL_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

add_executable(wirecal-sensor-sim sim/main.cpp)
target_link_libraries(wirecal-sensor-sim PRIVATE WireCal::sensor WireCal::flags)
install(TARGETS wirecal-sensor-sim RUNTIME DESTINATION bin)

if(WIRECAL_BUILD_GUI)
  add_executable(wirecal gui/main.cpp)
  target_link_libraries(wirecal PRIVATE WireCal::ui_wizard WireCal::flags)
  install(TARGETS wirecal RUNTIME DESTINATION bin)
endif()
