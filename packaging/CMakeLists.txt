# Install rules, desktop integration and CPack. Processed after app/,
# so the slidingarm target exists here.
include(GNUInstallDirs)

# The one name desktops, software centres and the icon theme know the app by.
set(SLIDINGARM_APP_ID io.github.slidingarm.slidingarm CACHE INTERNAL "Reverse-DNS application id")

# Only system libraries are linked: no RUNPATH (qt_standard_project_setup adds
# $ORIGIN entries, which Debian policy forbids for /usr/bin).
set_target_properties(slidingarm PROPERTIES INSTALL_RPATH "")

install(TARGETS slidingarm RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${SLIDINGARM_APP_ID}.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES ${SLIDINGARM_APP_ID}.metainfo.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
# icons/hicolor holds scalable/apps/<id>.svg and NxN/apps/<id>.png, the icon
# theme's own layout.
install(DIRECTORY icons/hicolor DESTINATION ${CMAKE_INSTALL_DATADIR}/icons)
# The presets are embedded in the binary too; installed copies are for users
# to read, copy and edit.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/scenarios/
  DESTINATION ${CMAKE_INSTALL_DATADIR}/slidingarm/scenarios
  FILES_MATCHING PATTERN "*.json")
# The Slurm job-array script for sharded sweeps (docs/cli.md, sweep): data, not a
# command of its own, so beside the presets rather than on the PATH.
install(PROGRAMS cluster/sweep-slurm.sh cluster/study-slurm.sh DESTINATION ${CMAKE_INSTALL_DATADIR}/slidingarm/cluster)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
  DESTINATION ${CMAKE_INSTALL_DOCDIR})

# Renders icons/hicolor/scalable into the PNG sizes; run by hand when the SVG
# changes (docs/packaging.md), so that a build needs no rasteriser.
add_executable(slidingarm_render_icon EXCLUDE_FROM_ALL tools/RenderIcon.cpp)
slidingarm_target_settings(slidingarm_render_icon)
target_link_libraries(slidingarm_render_icon PRIVATE Qt6::Gui Qt6::Svg)

# ---- CPack: a .deb for Debian 12 and a relocatable .tar.gz -------------------
set(CPACK_PACKAGE_NAME slidingarm)
set(CPACK_PACKAGE_VENDOR "the slidingarm authors")
set(CPACK_PACKAGE_CONTACT "the slidingarm authors <slidingarm@users.noreply.github.com>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
# Lines under 80 columns: dpkg shows the long description as written.
string(JOIN "\n" CPACK_PACKAGE_DESCRIPTION
  "A desktop simulator of the Type-2 fuzzy nonsingular fast terminal sliding"
  "mode controller (NFTSMC) of a two-link robot arm, compared with fuzzy and"
  "terminal sliding mode controllers by RMS tracking error. It has an"
  "interactive window for tweaking gains on a running arm and headless run and"
  "compare commands that write trajectories and metrics.")
set(CPACK_PACKAGE_HOMEPAGE_URL "https://github.com/slidingarm/slidingarm")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_RESOURCE_FILE_README ${PROJECT_SOURCE_DIR}/README.md)
set(CPACK_PACKAGE_FILE_NAME "slidingarm-${PROJECT_VERSION}-linux-${CMAKE_SYSTEM_PROCESSOR}")
set(CPACK_STRIP_FILES ON)
set(CPACK_SOURCE_IGNORE_FILES "/\\\\.git/" "/build/" "/out/")

# dpkg-shlibdeps names the package of every linked library (libqt6widgets6,
# libbullet3.24, ...) with the version built against; it needs dpkg-dev and file.
find_program(SLIDINGARM_DPKG_SHLIBDEPS dpkg-shlibdeps)
find_program(SLIDINGARM_FILE file)
if(SLIDINGARM_DPKG_SHLIBDEPS AND SLIDINGARM_FILE)
  set(CPACK_GENERATOR DEB TGZ)
else()
  message(STATUS "dpkg-shlibdeps or file not found: CPack makes the .tar.gz only (install dpkg-dev and file for the .deb)")
  set(CPACK_GENERATOR TGZ)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# Loaded at run time, so dpkg-shlibdeps cannot see them: the xcb platform
# plugin (without it the window cannot open) and Wayland support.
set(CPACK_DEBIAN_PACKAGE_DEPENDS "qt6-qpa-plugins")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "qt6-wayland, python3 (>= 3.11), python3-numpy")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

include(CPack)
