add_executable(wirecal-cli
  cli/main.cpp
  cli/Report.cpp)
target_link_libraries(wirecal-cli PRIVATE WireCal::session WireCal::calib WireCal::flags)
install(TARGETS wirecal-cli RUNTIME DESTINATION bin)
