# The 3D view needs a display with OpenGL >= 3.2: the test runs under Xvfb (Mesa llvmpipe). Its test
# cases are not discovered one by one, as discovery would need a display at build time.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
add_executable(test_ui_scene main.cpp SceneViewTest.cpp)
target_link_libraries(test_ui_scene PRIVATE WireCal::ui_scene WireCal::test_scene Catch2::Catch2 Qt6::Test
                                            WireCal::flags)
target_compile_definitions(test_ui_scene PRIVATE
  WIRECAL_TEST_ARTIFACTS_DIR="${CMAKE_BINARY_DIR}/test-artifacts")
add_test(NAME "ui.scene" COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:test_ui_scene>)
set_tests_properties("ui.scene" PROPERTIES LABELS ui.scene ENVIRONMENT "${WIRECAL_GUI_TEST_ENV}")
