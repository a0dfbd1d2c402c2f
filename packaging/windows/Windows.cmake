# Windows installers (CPack): NSIS by default, WiX with `cpack -G WIX`. Untested here: see README.md
# in this folder for the build recipe (MSYS2, UCRT64) and what remains to check on a Windows PC.
set(CPACK_GENERATOR "NSIS")
set(CPACK_PACKAGE_INSTALL_DIRECTORY "WireCal")
set(CPACK_NSIS_DISPLAY_NAME "WireCal ${PROJECT_VERSION}")
set(CPACK_NSIS_PACKAGE_NAME "WireCal")
set(CPACK_NSIS_MUI_ICON "${PROJECT_SOURCE_DIR}/packaging/windows/wirecal.ico")
set(CPACK_NSIS_INSTALLED_ICON_NAME "bin\\\\wirecal.exe")
set(CPACK_NSIS_ENABLE_UNINSTALL_BEFORE_INSTALL ON)
set(CPACK_NSIS_MODIFY_PATH ON)  # offers to put wirecal-cli on PATH
set(CPACK_NSIS_CREATE_ICONS_EXTRA
    "CreateShortCut '$SMPROGRAMS\\\\$STARTMENU_FOLDER\\\\WireCal.lnk' '$INSTDIR\\\\bin\\\\wirecal.exe'")
set(CPACK_NSIS_DELETE_ICONS_EXTRA "Delete '$SMPROGRAMS\\\\$START_MENU\\\\WireCal.lnk'")
# WiX: a stable upgrade code so that a newer MSI replaces an older one.
set(CPACK_WIX_UPGRADE_GUID "6C1B7B52-3E0E-4D5B-9B7C-2F3A4E5D6C7B")
set(CPACK_WIX_PRODUCT_ICON "${PROJECT_SOURCE_DIR}/packaging/windows/wirecal.ico")
set(CPACK_WIX_PROGRAM_MENU_FOLDER "WireCal")

# The Qt, VTK, NLopt and libmodbus DLLs and Qt's plugins (platforms/qwindows.dll, sqldrivers/qsqlite.dll,
# styles) go next to the programs: windeployqt collects Qt's, the others are copied from the prefix.
find_program(WIRECAL_WINDEPLOYQT windeployqt6 windeployqt)
if(WIRECAL_WINDEPLOYQT)
  install(CODE "execute_process(COMMAND \"${WIRECAL_WINDEPLOYQT}\" --no-translations --dir \"\${CMAKE_INSTALL_PREFIX}/bin\"
                \"\${CMAKE_INSTALL_PREFIX}/bin/wirecal.exe\" \"\${CMAKE_INSTALL_PREFIX}/bin/wirecal-cli.exe\")")
endif()
set(CMAKE_INSTALL_SYSTEM_RUNTIME_DESTINATION bin)
include(InstallRequiredSystemLibraries)
install(CODE "file(GET_RUNTIME_DEPENDENCIES
  EXECUTABLES \"\${CMAKE_INSTALL_PREFIX}/bin/wirecal.exe\" \"\${CMAKE_INSTALL_PREFIX}/bin/wirecal-cli.exe\"
  RESOLVED_DEPENDENCIES_VAR deps PRE_EXCLUDE_REGEXES \"api-ms-.*\" \"ext-ms-.*\"
  POST_EXCLUDE_REGEXES \".*[Ss]ystem32.*\")
  file(INSTALL \${deps} DESTINATION \"\${CMAKE_INSTALL_PREFIX}/bin\")")
