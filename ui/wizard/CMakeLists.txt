add_library(wirecal_ui_wizard STATIC
  SessionController.cpp
  LiveReadout.cpp
  StartPage.cpp
  SetupPage.cpp
  TeachPage.cpp
  ReviewPage.cpp
  ExportPage.cpp
  HistoryPage.cpp
  SceneWidget.cpp
  WizardWindow.cpp
  Pages.h SessionController.h SceneWidget.h WizardWindow.h Text.h)
add_library(WireCal::ui_wizard ALIAS wirecal_ui_wizard)
set_target_properties(wirecal_ui_wizard PROPERTIES AUTOMOC ON)
target_include_directories(wirecal_ui_wizard PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wirecal_ui_wizard
  PUBLIC Qt6::Widgets Qt6::Charts Qt6::Concurrent WireCal::ui_scene WireCal::session WireCal::sensor WireCal::exporters
         WireCal::store
         WireCal::calib
  PRIVATE WireCal::report
  PRIVATE WireCal::flags)
