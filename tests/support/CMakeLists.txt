# Generators of synthetic cells with known truth, shared by the tests and (later) the benchmarks.
add_library(wirecal_test_support STATIC SyntheticCell.cpp Process.cpp)
add_library(WireCal::test_support ALIAS wirecal_test_support)
target_include_directories(wirecal_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(wirecal_test_support PUBLIC WireCal::calib PRIVATE WireCal::flags)
