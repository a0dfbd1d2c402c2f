# GUI tests run under xvfb-run (Mesa software GL). Under the sanitizer preset, leak detection is off
# for them only: Mesa's driver and D-Bus (through Qt's platform plugin) keep allocations until exit
# inside system libraries, some from modules unloaded before LeakSanitizer runs, so they cannot be
# suppressed by name. AddressSanitizer and UBSan still check every access of these tests, and leak
# detection stays on for every other test.
if(WIRECAL_SANITIZE)
  set(WIRECAL_GUI_TEST_ENV "ASAN_OPTIONS=detect_leaks=0")
else()
  set(WIRECAL_GUI_TEST_ENV "")
endif()
add_subdirectory(scene)
add_subdirectory(wizard)
