# Packaging checks: the desktop file and metainfo validators, the
# committed icons, an install into a temporary prefix that runs the installed
# binary, and the .deb and .tar.gz built by CPack with their contents.
# Everything runs as CMake scripts, so only the validators are extra tools.

set(pkg_src ${PROJECT_SOURCE_DIR}/packaging)
set(pkg_id ${SLIDINGARM_APP_ID})
set(pkg_work ${CMAKE_CURRENT_BINARY_DIR}/work)

find_program(SLIDINGARM_DESKTOP_FILE_VALIDATE desktop-file-validate)
find_program(SLIDINGARM_APPSTREAMCLI appstreamcli)
find_program(SLIDINGARM_DPKG_DEB dpkg-deb)

if(SLIDINGARM_DESKTOP_FILE_VALIDATE)
  add_test(NAME packaging_desktop_file
    COMMAND ${SLIDINGARM_DESKTOP_FILE_VALIDATE} ${pkg_src}/${pkg_id}.desktop)
  # It exits 0 on hints and warnings alike; none is acceptable.
  set_tests_properties(packaging_desktop_file PROPERTIES
    FAIL_REGULAR_EXPRESSION "(error|warning|hint):")
else()
  message(STATUS "desktop-file-validate not found: packaging_desktop_file skipped")
endif()

if(SLIDINGARM_APPSTREAMCLI)
  # --strict: any issue above pedantic severity fails.
  add_test(NAME packaging_metainfo
    COMMAND ${SLIDINGARM_APPSTREAMCLI} validate --no-net --strict ${pkg_src}/${pkg_id}.metainfo.xml)
else()
  message(STATUS "appstreamcli not found: packaging_metainfo and packaging_installed_tree skipped")
endif()

add_test(NAME packaging_metainfo_version
  COMMAND ${CMAKE_COMMAND} -DMETAINFO=${pkg_src}/${pkg_id}.metainfo.xml
    -DVERSION=${PROJECT_VERSION} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckMetainfoVersion.cmake)

add_test(NAME packaging_icons
  COMMAND ${CMAKE_COMMAND} -DHICOLOR=${pkg_src}/icons/hicolor -DID=${pkg_id}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckIcons.cmake)

# One install into a temporary prefix, shared by the tests that need it.
set(prefix ${pkg_work}/prefix)
add_test(NAME packaging_install
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DID=${pkg_id} -DPYTHON_MODULE=$<TARGET_FILE_NAME:slidingarm_python>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/InstallTest.cmake)
set_tests_properties(packaging_install PROPERTIES FIXTURES_SETUP slidingarm_installed)

add_test(NAME packaging_installed_binary
  COMMAND ${CMAKE_COMMAND} -DPREFIX=${prefix} -DWORK=${pkg_work}/run
    -DVERSION=${PROJECT_VERSION} -DPYTHON=${SLIDINGARM_PYTHON_INTERPRETER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/InstalledRunTest.cmake)
set_tests_properties(packaging_installed_binary PROPERTIES
  FIXTURES_REQUIRED slidingarm_installed TIMEOUT 120)

if(SLIDINGARM_APPSTREAMCLI)
  # The installed tree as a software centre reads it: metainfo, the desktop
  # file it launches and the icon that file names, together.
  add_test(NAME packaging_installed_tree
    COMMAND ${SLIDINGARM_APPSTREAMCLI} validate-tree --no-net --strict ${prefix})
  set_tests_properties(packaging_installed_tree PROPERTIES FIXTURES_REQUIRED slidingarm_installed)
endif()

# packaging/ makes the .deb only when dpkg-shlibdeps and file are there.
if(SLIDINGARM_DPKG_DEB AND SLIDINGARM_DPKG_SHLIBDEPS AND SLIDINGARM_FILE)
  add_test(NAME packaging_deb
    COMMAND ${CMAKE_COMMAND} -DGENERATOR=DEB -DCPACK=${CMAKE_CPACK_COMMAND}
      -DCONFIG=${PROJECT_BINARY_DIR}/CPackConfig.cmake -DWORK=${pkg_work}/deb
      -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DID=${pkg_id} -DVERSION=${PROJECT_VERSION}
      -DPYTHON_MODULE=$<TARGET_FILE_NAME:slidingarm_python>
      -DBINARY=$<TARGET_FILE:slidingarm> -DDPKG_DEB=${SLIDINGARM_DPKG_DEB}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/PackageTest.cmake)
  set_tests_properties(packaging_deb PROPERTIES TIMEOUT 300)
else()
  message(STATUS "dpkg-deb or dpkg-shlibdeps not found: packaging_deb skipped")
endif()

add_test(NAME packaging_tgz
  COMMAND ${CMAKE_COMMAND} -DGENERATOR=TGZ -DCPACK=${CMAKE_CPACK_COMMAND}
    -DCONFIG=${PROJECT_BINARY_DIR}/CPackConfig.cmake -DWORK=${pkg_work}/tgz
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DID=${pkg_id} -DVERSION=${PROJECT_VERSION}
    -DPYTHON_MODULE=$<TARGET_FILE_NAME:slidingarm_python>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/PackageTest.cmake)
set_tests_properties(packaging_tgz PROPERTIES TIMEOUT 300)

get_property(pkg_tests DIRECTORY PROPERTY TESTS)
set_property(TEST ${pkg_tests} APPEND PROPERTY LABELS packaging)
set_property(TEST ${pkg_tests} APPEND PROPERTY ENVIRONMENT QT_QPA_PLATFORM=offscreen)

# The shipped Slurm array script, run as two array tasks and merged (docs/cli.md, sweep).
add_test(NAME packaging_sweep_shards
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/sweep-shards.sh $<TARGET_FILE:slidingarm>
          ${PROJECT_SOURCE_DIR}/packaging/cluster/sweep-slurm.sh)
set_tests_properties(packaging_sweep_shards PROPERTIES LABELS "packaging;app" TIMEOUT 300)

# The same for a study: three array tasks merged equal the whole study (docs/study.md).
add_test(NAME packaging_study_shards
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study-shards.sh $<TARGET_FILE:slidingarm>
          ${PROJECT_SOURCE_DIR}/packaging/cluster/study-slurm.sh)
set_tests_properties(packaging_study_shards PROPERTIES LABELS "packaging;app" TIMEOUT 300)
