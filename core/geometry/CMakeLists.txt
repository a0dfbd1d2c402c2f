add_library(wirecal_geometry STATIC
  Transform.cpp
  Conventions.cpp)
add_library(WireCal::geometry ALIAS wirecal_geometry)
target_include_directories(wirecal_geometry PUBLIC ${PROJECT_SOURCE_DIR}/core)
target_link_libraries(wirecal_geometry PUBLIC Eigen3::Eigen PRIVATE WireCal::flags)
